#pragma once
// The fur shader in its feature variants, each compiled the first time it is
// needed and kept: no wind maths when the wind is off, no length lookups
// without a length source, no opacity-correction pow when M = N, one shell per group of
// authored ones when fewer are drawn.

#include "gl_handle.hpp"

#include <cstdint>
#include <map>
#include <string>

namespace fur::gl {

// The uniform block binding point of fur.frag's ShellColours block.
constexpr GLuint kShellColoursBinding = 0;
// Texture units of fur.vert's buffer textures (units 0-3: diffuse, strand
// mask, length map, direction map).
constexpr GLuint kPaletteUnit = 4;
constexpr GLuint kMorphDeltaUnit = 5;
constexpr GLuint kMorphWeightUnit = 6;
// fur.frag's prefiltered shell layers (a 2D array; prefiltered_layers.hpp).
constexpr GLuint kPrefilteredUnit = 7;

struct ShellFeatures {
    bool shells = false;
    bool wind = false;
    bool lengthVertex = false;
    bool lengthTexture = false;
    bool lengthMeshUv = false;      // lengthTexture: read with the mesh's own UVs (LengthMapSpace::Mesh)
    bool opacityCorrection = false; // M > N: alpha^(N/M)
    bool shellGroups = false;       // M < N: each drawn shell composites its group of authored ones
    bool prefiltered = false;       // M < N instead: each drawn shell reads its group's prefiltered layer
    int stackedLayers = 0;          // ... or all M read by one drawn shell: M (a constant loop), else 0
    bool lit = false;               // the hair model (shells) or Lambert (base) under the stage
    bool maskStrand = false;        // lit: the secondary lobe masked by the strand mask
    bool maskNoise = false;         // lit: ... or by value noise
    int lights = 0;                 // lit: the stage's directional lights, 0..4 (a loop of constant length)
    bool lobes = false;             // lit shells: a specular lobe has a strength above 0
    bool rim = false;               // lit shells: the rim has a strength above 0
    bool skin = false;              // the pose's palette moves the vertices (fur/mesh/deformation.hpp)
    bool morph = false;             // the pose's morph weights add target deltas
    bool bare = false;              // base pass of a part without fur: its material's colour, lit
    bool motion = false;            // shells of a posed mesh: the bend against the surface's motion
    // uDiffuse is a material's base colour, read with the mesh's UVs (bare implies it).
    bool meshColour = false;
    bool groom = false;       // shells: the direction map and gravity bend the strand (length kept)
    bool strandShape = false; // shells: taper, length variation, density, curl, clumping (StrandSettings)
    bool fins = false; // (with shells) the fin pass: quads on the mesh's edges (FinSettings, gpu_fins.hpp)
    // Renderer::ShellPassProbe's reads taken out (plain shells only).
    bool probeNoDiffuse = false;
    bool probeNoMask = false;
    // uDiffuse holds the diffuse's RGB and the mask's red in alpha (one read; packed_shell_texels.hpp).
    bool packedMask = false;
    // (shells, not fins) the shells of surface turned well away from the eye
    // clipped: hidden behind a closed mesh's near side (fur/render/hidden_shells.hpp).
    bool hiddenShellCull = false;

    std::uint64_t key() const;    // every field above, distinct per combination (lights: 3 bits)
    std::string describe() const; // e.g. "shells+wind+correction"
};

struct ShellProgram {
    Program program;
    GLint modelViewProjection = -1, uvScale = -1, uvOffset = -1, meshToFur = -1, meshUvScale = -1,
          meshUvOffset = -1;
    GLint rampCount = -1, rampMode = -1, rampPosition = -1, rampColour = -1;
    GLint shellSpacing = -1, shellCount = -1, firstShell = -1, lengthScale = -1;
    GLint phase = -1, waveScale = -1, stiffness = -1, bend = -1;
    GLint motionScale = -1, motionMaxBend = -1, paletteSize = -1, morphWeightCount = -1;
    GLint opacityExponent = -1;
    GLint groomAngle = -1, groomProfile = -1, gravity = -1, gravityStrength = -1;
    GLint strandDensity = -1, taper = -1, lengthVariation = -1, curl = -1, clumping = -1, clumps = -1;
    GLint authored = -1, authoredSpacing = -1, viewportHalf = -1;
    GLint finTipFirst = -1, finStrength = -1, finFade = -1;
    GLint spanFilter = -1, footprintFilter = -1;
    // FUR_LIT
    GLint modelLinear = -1, normalMatrix = -1, eyeFromOrigin = -1, ambientSH = -1;
    GLint lightDirection = -1, lightRadiance = -1, occlusion = -1, occlusionCurve = -1;
    GLint normalBlend = -1, wrap = -1;
    GLint primaryColour = -1, primaryExponent = -1, primaryShift = -1;
    GLint secondaryColour = -1, secondaryExponent = -1, secondaryShift = -1;
    GLint rimColour = -1, rimPower = -1, rimFocus = -1, maskScale = -1, maskSeed = -1;
};

class ShellPrograms {
public:
    // Compiles on first use; throws fur::Error with the driver's log.
    const ShellProgram& get(const ShellFeatures& features);
    std::size_t compiledCount() const { return m_programs.size(); }

private:
    std::map<std::uint64_t, ShellProgram> m_programs;
};

} // namespace fur::gl
