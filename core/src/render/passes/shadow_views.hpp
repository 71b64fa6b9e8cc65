#pragma once
// The body's shadow maps' views (docs/shading.md, "Shadows cast by the
// body"): per shadowed light, an orthographic view from the light fitted
// round the posed mesh and its fur's reach, and where a world point lies in
// it. The shadow pass (render/passes/shadow_pass.hpp) draws them; the
// frame block hands them to fur.frag.

#include <fur/lighting/stage.hpp>
#include <fur/mesh/bounds.hpp>
#include <fur/render/render_types.hpp>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace fur {

// One light's map: where a world point (from the mesh origin) lies in it.
struct ShadowView {
    int layer = -1;             // the light's layer, -1 for a light without shadows
    glm::dmat4 fromWorld{1.0};  // to [0, 1]^3: the map's u, v, and depth (0 at the light's side)
    double texel = 0.0;         // a texel's side, world units
    double depthPerWorld = 0.0; // the map's depth per world unit along the light
};

// How far out along the normal, times sin(N, L), in texels, a receiver is
// read so that a plane does not shadow itself (docs/shading.md): the
// filter (one 2x2 comparison) reads the four texel centres round the
// lookup, up to 1 texel away along each axis, sqrt 2 = 1.41 along a
// diagonal, and each holds its centre's depth.
inline constexpr double kShadowNormalOffsetTexels = 1.5;

// The light's orthographic view round `worldBounds` (from the mesh origin,
// not empty), towards the light along `towardsLight` (unit), on a square
// map of `size` texels: its u and v span the bounds' shadow with a margin of
// the filter's reach on each side, its depth the extent along the light of
// `depthBounds` (empty: `worldBounds`; points beyond either end are clamped:
// a caster nearer the light still casts, a receiver beyond the far end is
// behind everything).
ShadowView fitShadowView(const Bounds& worldBounds, const glm::dvec3& towardsLight, int size,
                         const Bounds& depthBounds = {});

struct FrameShadows {
    std::array<ShadowView, kMaxStageLights> lights{};
    int maps = 0;    // layers drawn: 0, no shadow maps this frame
    int casting = 0; // bit i: light i has a map (the shaders' FUR_SHADOW_MAP)
    int size = 0;    // texels on a side
    // The fur's shadow maps (render/passes/fur_shadow_pass.hpp): texels on a
    // side (furShadowSize, set with the frame's size), and the first opacity
    // layer's depth behind the outermost shell, world units (the fur's
    // reach: the others end at 2, 4 and 8 times it).
    int furSize = 0;
    double furLayer = 0.0;
};

// The fur's maps' side for a frame whose larger side is `frameSide` pixels:
// four times that, a power of two, at most half the body's map and 1024,
// at least 128 (docs/shading.md, "Shadows cast by the fur", has the
// figures: coarser maps miss the fur's outline as the light sees it). Its
// shells are drawn into it twice, so a small frame (a thumbnail, a test)
// does not pay for a full-size map.
int furShadowSize(int bodyMapSize, int frameSide);
// The opacity layers' side for fur maps of `furSize`: half of it. Each
// coverage texel is one fragment of every caster shell (the maps' main
// cost), and the layers are read filtered, so they hold the coverage's
// average over 2 x 2 of the start's texels, each counted against its own
// start (fur.frag's FUR_FUR_CASTER 2); the start, which jumps at the
// fur's outline, keeps the full side.
int furOpacitySize(int furSize);

// The shells drawn into the fur's maps: at most this many of the M drawn,
// evenly spaced (shells.vert's FUR_FUR_CASTER), each standing for M / that
// many; the optical depth is an integral over the fur's height, smooth
// enough for fewer samples than the frame's shells, and each costs a draw
// over the whole map.
inline constexpr int kMaxFurCasterShells = 8;
int furCasterShells(int drawn);

// A lit frame's shadowed lights and their views: each of the stage's
// lights (at most kMaxStageLights) that casts shadows,
// towards it as the lighting places it (the view of `params.camera`, the
// stage frame `stage`), round `worldBounds` (from the mesh origin: the
// furred parts', so a large bare ground does not spread the texels; only
// what lies over them from the light can shadow them, and a receiver
// outside reads the map's border, lit), its depth over `depthBounds` (the
// whole shown mesh's; empty: `worldBounds`), on maps of the stage's size
// kept within its limits and `largestSize` (the GPU's largest texture).
FrameShadows frameShadows(const FrameParams& params, const Bounds& worldBounds, const Bounds& depthBounds,
                          const glm::dmat3& stage, int largestSize);

} // namespace fur
