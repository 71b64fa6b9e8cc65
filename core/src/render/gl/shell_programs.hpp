#pragma once
// The fur shader in its feature variants, each compiled the first time it is
// needed and kept: no wind maths when the wind is off, no length lookups
// without a length source, no opacity-correction pow when M = N, one shell per group of
// authored ones when fewer are drawn.

#include "gl_handle.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace fur::gl {

// The uniform block binding point of fur.frag's ShellColours block.
constexpr GLuint kShellColoursBinding = 0;
// Texture units of the vertex shaders' buffer textures (units 0-3: diffuse, strand
// mask, length map, direction map).
constexpr GLuint kPaletteUnit = 4;
constexpr GLuint kMorphDeltaUnit = 5;
constexpr GLuint kMorphWeightUnit = 6;
// fur.frag's prefiltered shell layers (a 2D array; prefiltered_layers.hpp).
constexpr GLuint kPrefilteredUnit = 7;
// fur.frag's light through the fur: the mask's line means (a 3D texture; coverage_lines.hpp).
constexpr GLuint kCoverageLinesUnit = 8;
// ... and the vertex shaders' height profile of a shaped strand's coverage.
constexpr GLuint kCoverageProfileUnit = 9;
// fur.frag's shadow maps (a 2D array of depths; render/passes/shadow_pass.hpp).
constexpr GLuint kShadowMapUnit = 10;
// ... and the fur's shadow maps: its outermost shell's depth from each light
// and the opacity layers behind it (render/passes/fur_shadow_pass.hpp).
constexpr GLuint kFurNearestUnit = 11;
constexpr GLuint kFurOpacityUnit = 12;

// Every feature of the fur shader, described once: X(member, type, key
// bits, name in describe(), #define, how describe() and the define show it).
// Show: Lead ("shells" or "base"), Flag ("+name" and the define when on),
// Glued ("name" right after the feature before it, when on), Count ("name"
// and the number, the define with the number, when above 0), CountWithPrevious
// (the same whenever the feature before it is on, 0 included).
#define FUR_SHELL_FEATURES(X)                                                                                \
    X(shells, bool, 1, "shells", "FUR_SHELLS", Lead)                                                         \
    X(wind, bool, 1, "wind", "FUR_WIND", Flag)                                                               \
    X(lengthVertex, bool, 1, "vertex-length", "FUR_LENGTH_VERTEX", Flag)                                     \
    X(lengthTexture, bool, 1, "length-map", "FUR_LENGTH_TEXTURE", Flag)                                      \
    /* lengthTexture: read with the mesh's own UVs (LengthMapSpace::Mesh) */                                 \
    X(lengthMeshUv, bool, 1, "(mesh-uv)", "FUR_LENGTH_MESH_UV", Glued)                                       \
    /* M > N: alpha^(N/M) */                                                                                 \
    X(opacityCorrection, bool, 1, "correction", "FUR_OPACITY_CORRECTION", Flag)                              \
    /* M < N: each drawn shell composites its group of authored ones */                                      \
    X(shellGroups, bool, 1, "groups", "FUR_SHELL_GROUPS", Flag)                                              \
    /* M < N instead: each drawn shell reads its group's prefiltered layer */                                \
    X(prefiltered, bool, 1, "prefiltered", "FUR_PREFILTERED", Flag)                                          \
    /* ... or all M read by one drawn shell: M (a constant loop, M < N <= 256), else 0 */                    \
    X(stackedLayers, int, 8, "-stack", "FUR_PREFILTERED_STACK", Count)                                       \
    /* the hair model (shells) or Lambert (base) under the stage */                                          \
    X(lit, bool, 1, "lit", "FUR_LIT", Flag)                                                                  \
    /* lit: the stage's directional lights, 0..kMaxStageLights (a loop of constant length) */                \
    X(lights, int, 3, "", "FUR_LIGHTS", CountWithPrevious)                                                   \
    X(lobes, bool, 1, "lobes", "FUR_LOBES", Flag)                  /* lit shells: a specular lobe above 0 */ \
    X(rim, bool, 1, "rim", "FUR_RIM", Flag)                        /* lit shells: the rim above 0 */         \
    X(maskStrand, bool, 1, "strand-mask", "FUR_MASK_STRAND", Flag) /* the secondary lobe masked by ... */    \
    X(maskNoise, bool, 1, "noise-mask", "FUR_MASK_NOISE", Flag)    /* ... or by value noise */               \
    /* lit shells: each light's diffuse and lobes times the light through the fur above */                   \
    X(selfShadow, bool, 1, "self-shadow", "FUR_SELF_SHADOW", Flag)                                           \
    /* lit: the lights with a shadow map (FrameSetup::shadows), bit i light i: each reads its own; */        \
    /* the others compile no read at all */                                                                  \
    X(shadowMap, int, 4, "+shadow-map", "FUR_SHADOW_MAP", Count)                                             \
    /* the shadow pass: the posed triangles' depth from a light, nothing shaded (shadow.frag) */             \
    X(shadowCaster, bool, 1, "caster", "FUR_SHADOW_CASTER", Flag)                                            \
    /* the fur's shadow pass (render/passes/fur_shadow_pass.hpp): plain unlit shells from a light, 1 */      \
    /* the outermost's depth (shadow.frag), 2 their coverage into the opacity layers (fur.frag) */           \
    X(furCaster, int, 2, "+fur-caster", "FUR_FUR_CASTER", Count)                                             \
    X(skin, bool, 1, "skin", "FUR_SKIN", Flag)       /* the pose's palette moves the vertices */             \
    X(morph, bool, 1, "morph", "FUR_MORPH", Flag)    /* the pose's morph weights add target deltas */        \
    X(bare, bool, 1, "bare", "FUR_BARE", Flag)       /* base pass of a part without fur: its colour, lit */  \
    X(motion, bool, 1, "motion", "FUR_MOTION", Flag) /* posed shells: the bend against the motion */         \
    /* the tiled slots by real size: each UV island by its own size (attribute 11;                           \
     * TextureSettings::tileSize) */                                                                         \
    X(tileBySize, bool, 1, "tile-by-size", "FUR_TILE_BY_SIZE", Flag)                                         \
    /* ... or on the rest pose's axis planes, blended by the normal (TextureSettings::projection) */         \
    X(triplanar, bool, 1, "triplanar", "FUR_TRIPLANAR", Flag)                                                \
    /* uDiffuse is a material's base colour, read with the mesh's UVs (bare needs it) */                     \
    X(meshColour, bool, 1, "mesh-colour", "FUR_MESH_COLOUR", Flag)                                           \
    X(groom, bool, 1, "groom", "FUR_GROOM", Flag) /* the direction map and gravity bend the strand */        \
    X(strandShape, bool, 1, "strand-shape", "FUR_STRAND_SHAPE", Flag) /* StrandSettings */                   \
    X(fins, bool, 1, "fins", "FUR_FINS", Flag) /* the fin pass: quads on the edges (gpu_fins.hpp) */         \
    /* ShellPassProbe's reads taken out (plain shells only) */                                               \
    X(probeNoDiffuse, bool, 1, "probe-no-diffuse", "FUR_PROBE_NO_DIFFUSE", Flag)                             \
    X(probeNoMask, bool, 1, "probe-no-mask", "FUR_PROBE_NO_MASK", Flag)                                      \
    /* uDiffuse holds the diffuse's RGB and the mask's red (one read; packed_shell_texels.hpp) */            \
    X(packedMask, bool, 1, "packed", "FUR_PACKED_MASK", Flag)                                                \
    /* (shells, not fins) the surface turned well away clipped (fur/render/hidden_shells.hpp) */             \
    X(hiddenShellCull, bool, 1, "hidden-cull", "FUR_HIDDEN_SHELL_CULL", Flag)                                \
    /* fur::ShaderChecks (tests): non-finite colours shown, and the NaN that proves it */                    \
    X(checkNonFinite, bool, 1, "check-nonfinite", "FUR_CHECK_NONFINITE", Flag)                               \
    /* a graded lit frame (Stage::graded): colours above 1 kept for the resolve's exposure and curve */      \
    X(graded, bool, 1, "graded", "FUR_GRADED", Flag)                                                         \
    X(injectNaN, bool, 1, "inject-nan", "FUR_INJECT_NAN", Flag)

struct ShellFeatures {
#define FUR_SHELL_FEATURE_MEMBER(member, type, bits, name, define, show) type member = {};
    FUR_SHELL_FEATURES(FUR_SHELL_FEATURE_MEMBER)
#undef FUR_SHELL_FEATURE_MEMBER

    std::uint64_t key() const;    // every field above, distinct per combination
    std::string describe() const; // e.g. "shells+wind+correction"
    std::vector<std::string> defines() const;
    // The pass's entry vertex shader (shaders/*.vert: base, shells, grouped,
    // prefiltered, stacked, fins), which includes the modules it needs.
    std::string_view vertexEntry() const;
    // ... and its fragment shader: fur.frag, or shadow.frag for the caster.
    std::string_view fragmentEntry() const;
    // Why the shaders cannot build this combination ("fins with hidden-cull:
    // ..."), or empty. ShellPrograms::get refuses an invalid one.
    std::string invalidReason() const;
};

// A compiled variant. Its uniforms are the three blocks of
// gl/uniform_blocks.hpp (bound at their binding points when it is made) and
// its samplers (set to their units then); nothing is looked up per frame.
struct ShellProgram {
    Program program;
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
