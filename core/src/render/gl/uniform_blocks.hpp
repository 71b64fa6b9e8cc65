#pragma once
// The fur programs' three std140 uniform blocks (shaders/modules/
// uniform_blocks.glsl), by how often they change: FurFrame each frame,
// FurMaterial when the preset does, FurPass per pass. The structs are the
// blocks' bytes, member for member in the shader's order with std140's
// padding written out; tests/gl/uniform_blocks_test.cpp checks every
// member's offset against what the driver reports. One buffer of each kind
// serves every program variant, uploaded only when its bytes change.

#include "gl_handle.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

namespace fur::gl {

constexpr GLuint kFrameBlockBinding = 1; // 0 is kShellColoursBinding
constexpr GLuint kMaterialBlockBinding = 2;
constexpr GLuint kPassBlockBinding = 3;

struct FrameBlock {
    float modelViewProjection[16] = {};
    float modelLinear[3][4] = {}; // a mat3: three columns padded to vec4
    float normalMatrix[3][4] = {};
    float eyeFromOrigin[3] = {};
    float meshToFur = 1.0f;
    float ambientSH[9][4] = {}; // vec3 arrays: a vec4 stride
    float lightDirection[4][4] = {};
    float lightRadiance[4][4] = {};
    float bend[3] = {};
    float phase = 0.0f;
    float gravity[3] = {};
    float waveScale = 0.0f;
    float viewportHalf[2] = {};
    float padding[2] = {};
    // The shadow maps (FUR_SHADOW_MAP, render/passes/shadow_pass.hpp): per
    // light, a point from the mesh origin (world) to its map's [0, 1]^3, and
    // x its layer (-1: no shadow), y a texel's side in world units, z the
    // normal offset's reach in texels.
    float shadowFromWorld[4][16] = {};
    float shadowMap[4][4] = {};
    // The fur's shadow maps (render/passes/fur_shadow_pass.hpp), per light:
    // x the first opacity layer's depth (of the map's [0, 1]), y the optical
    // depth of full coverage over the fur's length, z the map's depth units
    // per world unit, w the shells drawn into it (furCasterShells).
    float furShadow[4][4] = {};
};

struct MaterialBlock {
    float uvScale[2] = {};
    float uvOffset[2] = {};
    float meshUvScale[2] = {};
    float meshUvOffset[2] = {};
    float taper[2] = {};
    float curl[2] = {};
    float rimColour[3] = {};
    float rimPower = 0.0f;
    float primaryColour[3] = {};
    float primaryExponent = 0.0f;
    float secondaryColour[3] = {};
    float secondaryExponent = 0.0f;
    std::int32_t rampCount = 0;
    std::int32_t rampMode = 0;
    std::uint32_t maskSeed = 0;
    std::uint32_t footprintFilter = 0; // a bool: 0 or 1
    float lengthScale = 0.0f;
    float stiffness = 0.0f;
    float motionScale = 0.0f;
    float motionMaxBend = 0.0f;
    float groomAngle = 0.0f;
    float groomProfile = 0.0f;
    float gravityStrength = 0.0f;
    float strandDensity = 0.0f;
    float lengthVariation = 0.0f;
    float clumping = 0.0f;
    float clumps = 0.0f;
    float occlusionCurve = 0.0f;
    float normalBlend = 0.0f;
    float wrap = 0.0f;
    float primaryShift = 0.0f;
    float secondaryShift = 0.0f;
    float rimFocus = 0.0f;
    float maskScale = 0.0f;
    float finStrength = 0.0f;
    float finFade = 0.0f;
    float authoredSpacing = 0.0f;
    float spanFilter = 0.0f;
    float tileScale = 0.0f; // 1 / TextureSettings::tileSize; 0: per UV
    std::uint32_t clumpSeed = 0;
    float triplanarSharpness = 0.0f; // the normal's components to this power: each plane's share
    float selfShadow = 0.0f;         // ShadingSettings::selfShadow (FUR_SELF_SHADOW)
    float selfShadowDensity = 0.0f;
    float padding[1] = {};          // the array below starts on 16 bytes
    float rampPosition[16][4] = {}; // a float array: a vec4 stride
    float rampColour[16][4] = {};
};

struct PassBlock {
    float shellSpacing = 0.0f;
    float shellCount = 1.0f;
    std::int32_t firstShell = 0;
    std::int32_t authored = 0;
    float opacityExponent = 1.0f;
    float occlusion = 0.0f;
    std::int32_t finTipFirst = 0;
    std::int32_t paletteSize = 0;
    std::int32_t morphWeightCount = 0;
    std::int32_t shadowLight = 0; // the shadow pass: the light whose map is drawn
    float padding[2] = {};
};

static_assert(offsetof(FrameBlock, meshToFur) == 172 && offsetof(FrameBlock, ambientSH) == 176 &&
                  offsetof(FrameBlock, viewportHalf) == 480 && offsetof(FrameBlock, shadowFromWorld) == 496 &&
                  sizeof(FrameBlock) == 880,
              "std140: FurFrame");
static_assert(offsetof(MaterialBlock, rampCount) == 96 && offsetof(MaterialBlock, rampPosition) == 224 &&
                  sizeof(MaterialBlock) == 736,
              "std140: FurMaterial");
static_assert(sizeof(PassBlock) == 48, "std140: FurPass");

// A member's name in the shader, its offset in the struct, and for an
// array its stride (0 otherwise): what the test compares with the driver's.
struct BlockMember {
    const char* name;
    std::size_t offset;
    std::size_t arrayStride;
};
std::span<const BlockMember> frameBlockMembers();
std::span<const BlockMember> materialBlockMembers();
std::span<const BlockMember> passBlockMembers();

// The passes' own FurPass buffers, so a frame's passes never rewrite one
// buffer between draws.
// The shadow pass has one a light (render/passes/shadow_pass.hpp).
enum class PassKind { Base, Bare, Fins, Shells, Shadow0, Shadow1, Shadow2, Shadow3 };

class UniformBlockBuffers {
public:
    // Binds each block's buffer at its binding point, writing what changed
    // since that buffer was last written.
    void bindFrame(const FrameBlock& block);
    void bindMaterial(const MaterialBlock& block);
    void bindPass(PassKind pass, const PassBlock& block);
    // Bytes written to the buffers so far (tests: an unchanged frame writes none).
    std::size_t bytesWritten() const { return m_bytesWritten; }

private:
    struct Cached {
        Buffer buffer;
        std::size_t size = 0;
        unsigned char bytes[std::max({sizeof(FrameBlock), sizeof(MaterialBlock), sizeof(PassBlock)})] = {};
    };
    void bind(Cached& cached, GLuint binding, const void* data, std::size_t size);

    Cached m_frame, m_material, m_pass[8];
    std::size_t m_bytesWritten = 0;
};

// Every fur program's three blocks at their binding points.
void bindUniformBlocks(GLuint program);

} // namespace fur::gl
