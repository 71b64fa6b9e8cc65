#pragma once
// What a Renderer keeps between frames: the mesh, textures and programs on
// the GPU, the preset, the last frame, and the diagnostics' switches. The
// passes (render/passes/) draw from it; renderer.cpp owns it.

#include "render/float_blend_target.hpp"
#include "render/gl/gpu_fins.hpp"
#include "render/gl/gpu_mesh.hpp"
#include "render/gl/gpu_texture.hpp"
#include "render/gl/prefiltered_layers.hpp"
#include "render/gl/shell_programs.hpp"
#include "render/gl/uniform_blocks.hpp"
#include "render/passes/shadow_views.hpp"

#include <fur/material/material_textures.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/render_types.hpp>
#include <fur/render/renderer_diagnostics.hpp>
#include <fur/render/shell_plan.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace fur {

// Texture units 0-3 and what an empty slot's 1x1 texel holds.
enum TextureSlotIndex { kDiffuseSlot = 0, kMaskSlot = 1, kLengthSlot = 2, kDirectionSlot = 3 };
inline constexpr float kWhiteTexel[4] = {1.0f, 1.0f, 1.0f, 1.0f};
inline constexpr float kNoDirectionTexel[4] = {0.5f, 0.5f, 0.0f, 1.0f}; // a direction map's "no bend"

struct RendererState {
    Preset preset;
    std::optional<gl::GpuMesh> mesh;
    // Made from the mesh on the first frame with fins (gl/gpu_fins.hpp).
    std::optional<gl::GpuFins> fins;
    gl::Texture diffuse, alpha, length, direction;
    // The diffuse's RGB and the mask's red in one texture where that is
    // exact (render/packed_shell_texels.hpp): plain, lit and grouped shells
    // read it once. Empty (id 0) otherwise.
    gl::Texture packedTexels;
    // The mesh's material colours (MaterialTextures::baseColours), and for
    // materials past their end the factor alone (made with the mesh).
    std::vector<gl::Texture> baseColours;
    std::vector<std::uint64_t> baseColourHashes;
    std::vector<gl::Texture> factorTexels;
    // What lit frames read instead (linear light, docs/shading.md): the
    // sRGB-encoded colour textures as sRGB copies (gl::srgbCopy), decoded
    // as they are read; made on the first lit frame after an upload. An
    // empty texture where the original is read as it is (linear already; a
    // material's colour from its factor alone is linear by glTF's rule).
    struct LinearColours {
        bool made = false;
        gl::Texture diffuse, packed;
        std::vector<gl::Texture> materials;
    };
    LinearColours linearColours;
    gl::Texture white; // glTF's default material
    std::uint64_t meshHash = 0;
    std::uint64_t textureHashes[4] = {0, 0, 0, 0};
    // Each slot's image as uploaded (0 x 0 for an empty slot's neutral texel).
    struct UploadedSize {
        int width = 0, height = 0, channels = 0;
        bool highDynamicRange = false; // a float texture, not 8-bit
    };
    UploadedSize uploadedSizes[4];
    bool texturesUploaded = false;
    // Bumped whenever something that shapes the image changes; the last
    // frame remembers the revision, parameters and target it was drawn with.
    std::uint64_t revision = 1;
    struct LastFrame {
        std::uint64_t revision = 0;
        FrameParams params;
        RenderTarget target;
    };
    std::optional<LastFrame> lastFrame;
    TextureMaxima textureMax;
    bool texturesMipmapped = false;
    gl::ShellPrograms programs;
    // The programs' FurFrame, FurMaterial and FurPass buffers, written when
    // their bytes change.
    gl::UniformBlockBuffers blocks;
    // The diagnostics' switches (fur/render/renderer_diagnostics.hpp).
    bool separateDraws = false;
    bool countFragments = false;
    bool skipInvisible = true;
    ShellPassProbe probe;
    ShaderChecks checks;
    gl::Query fragmentQuery;
    UploadCounts uploads;
    // The authored shells' ramp colours for grouped frames (fewer shells
    // than authored), a uniform block, and what they were made from:
    // uploaded again only when the ramp or the authored count change.
    std::optional<std::pair<ColourRamp, int>> shellColoursKey;
    std::vector<float> authoredColours; // what the block holds, unpadded (authoredShellColours)
    gl::Buffer shellColours;
    // Far fur's layers (fur/render/prefiltered_shells.hpp), per drawn count.
    gl::PrefilteredLayers prefilteredLayers;
    FloatBlendTarget floatTarget; // BlendPrecision::Float frames blend here
    // The light through the fur's line means of the mask (coverage_lines.hpp),
    // a 3D texture made on the first self-shadowed frame after the mask
    // changes, from the mask as last uploaded.
    Image maskImage;
    gl::Texture coverageLines;
    gl::Texture coverageProfile; // CoverageLines::heightProfile: 16 x 1, float
    std::uint64_t coverageLinesHash = 0;
    std::optional<StrandSettings> coverageLinesShape; // the shape they were made for (none: the mask's red)
    // The environment's backdrop (render/passes/backdrop_pass.hpp): the
    // image on the GPU and the picture it is of (held, so the address
    // stays its), made on the first frame that shows it.
    struct BackdropImage {
        std::shared_ptr<const EnvironmentPicture> picture;
        const Image* image = nullptr;
        gl::Texture texture;
        gl::Program program;
        gl::VertexArray emptyVertices;
    };
    BackdropImage backdrop;
    // The body's shadow maps (render/passes/shadow_pass.hpp): one depth
    // layer per shadowed light and a framebuffer on each, made on the first
    // frame that casts shadows.
    struct ShadowMaps {
        gl::Texture depth; // GL_TEXTURE_2D_ARRAY, 32-bit float depth
        std::vector<gl::Framebuffer> layers;
        int size = 0;
        int count = 0;
    };
    ShadowMaps shadowMaps;
    // The fur's shadow maps (render/passes/fur_shadow_pass.hpp): per
    // shadowed light a layer of the outermost shell's depth and one of the
    // opacity layers, a framebuffer on each, made with the body's.
    struct FurShadowMaps {
        gl::Texture nearest; // GL_TEXTURE_2D_ARRAY, 32-bit float depth
        gl::Texture opacity; // GL_TEXTURE_2D_ARRAY, RGBA16F: the four layers
        std::vector<gl::Framebuffer> nearestLayers;
        std::vector<gl::Framebuffer> opacityLayers;
        int size = 0;
        int count = 0;
    };
    FurShadowMaps furShadowMaps;
    FrameShadows lastShadows; // the last frame's (RendererDiagnostics::shadowMap)

    // Uploads the changed slots and material colours; a failure leaves the
    // previous set.
    void uploadTextures(const MaterialTextures& textures);
    // Makes the authored shells' colour block for `authored` shells unless
    // it holds them already.
    void prepareShellColours(int authored);
    // Binds drawn shells' prefiltered layers on their unit, made first when
    // the textures or the ramp changed or the count is new. Leaves the draw
    // framebuffer and viewport unset when it made any.
    void bindPrefilteredLayers(int authored, int drawn);
    // Binds the mask's line means on their unit, made first when the mask changed.
    void bindCoverageLines();
    // Makes linearColours unless they are made.
    void prepareLinearColours();
    // What unit 0 holds for a material's colour, the preset's diffuse and
    // its packed texels; `linear`: in a lit frame (prepareLinearColours first).
    GLuint materialColour(int material, bool linear) const;
    GLuint diffuseTexture(bool linear) const;
    GLuint packedTexture(bool linear) const;
    ContentMaxima maxima() const;
    // The preset combs and there is a direction map to comb by.
    bool combsWithMap() const { return preset.groom.combs() && uploadedSizes[kDirectionSlot].width > 0; }
};

} // namespace fur
