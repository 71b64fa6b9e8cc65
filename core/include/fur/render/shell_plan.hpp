#pragma once
// What a frame needs drawn, decided once for the GPU renderer and the CPU
// reference alike (docs/design.md, "Skip what a scene does not need"): how many shells (authored, overridden
// or adaptive), how many of them can show at all, and whether the fur is in view.

#include <fur/image/image.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/mesh/bounds.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/camera.hpp>
#include <fur/render/render_types.hpp>

#include <glm/mat4x4.hpp>

namespace fur {

// The largest values the textures and length factors reach: a shell whose
// alpha is zero wherever they are at their largest cannot show.
struct ContentMaxima {
    double diffuseAlpha = 1.0; // of the diffuse map (1 when there is none)
    double mask = 1.0;         // of the strand mask (1 when there is none)
    double length = 1.0;       // length factor in use (vertex factors or length map), before length.scale
};

// The largest value of each texture, measured once when textures change.
struct TextureMaxima {
    double diffuseAlpha = 1.0;
    double mask = 1.0;
    double lengthMap = 1.0;
    bool hasLengthMap = false;
};
TextureMaxima textureMaxima(const Image& diffuse, const Image& mask, const Image& lengthMap);

// What the preset's length source makes of the maxima.
ContentMaxima contentMaxima(const Preset& preset, const TextureMaxima& textures, bool meshHasLengthFactors,
                            double meshMaxLengthFactor);
// The same, measured from a mesh and its textures on the CPU (the renderer
// measures what it uploaded): for callers without a renderer.
ContentMaxima contentMaxima(const Preset& preset, const Mesh& mesh, const MaterialTextures& textures);

struct ShellPlan {
    int drawn = 0;                 // M: the layer divisor and the shells' spacing follow it
    int instances = 0;             // shells actually drawn: M less the trailing shells that cannot show
    bool culled = false;           // the drawn mesh's fur bounds are outside the view: nothing is drawn
    bool adaptive = false;         // M came from the LOD rule (lod.enabled)
    bool prefiltered = false;      // M < N prefiltered shells (fur/render/prefiltered_shells.hpp)
    bool prefilteredStack = false; // ... read by one drawn shell at the fur's mean height
    bool added = false;            // M > N from the close-up rule: blended in half float
    double furDepthPixels = 0.0;   // the fur's length on screen at its nearest point (furred parts)
    // The furred parts' fur bounds in the world wholly beyond the near
    // plane: the eye outside them, nothing cut open (fur/render/hidden_shells.hpp).
    bool eyeOutsideFur = false;
};

// The furthest the fur can reach from the surface in the mesh's units
// (maxFurReach: shell length, sway, bend; times the length scale, the
// largest length factor and `furScale`: FrameParams::furScale).
double furReach(const Preset& preset, double maxLengthFactor, double furScale = 1.0);

// The mesh bounds grown by furReach, in model space.
Bounds furBounds(const Preset& preset, const Bounds& meshBounds, double maxLengthFactor,
                 double furScale = 1.0);

// True when every corner of `worldBounds` lies outside one and the same
// clip plane of `viewProjection` (conservative: false whenever unsure).
bool outsideFrustum(const Bounds& worldBounds, const glm::dmat4& viewProjection);

// The full fur length (world units) as it would appear on screen at the
// nearest view depth of the world-space bounds, in pixels.
double projectedFurDepthPixels(const Camera& camera, const Bounds& worldBounds, double furLength,
                               int viewportHeight);

// The LOD rule: ceil(shellsPerPixel x fur depth), at least min(minShells,
// authored), at most authored. When fewer shells are grouped (opacity
// correction on), the authored count wherever that is more than half of it:
// more grouped shells than that were not faster. Monotone in the depth.
int adaptiveShellCount(const LodSettings& lod, int authored, double furDepthPixels, bool grouped);

// The LOD rule's far fur, for a prefilterable preset: where the fur depth
// is at most lod.prefilterDepth, ceil(fur depth / lod.prefilterParallax)
// prefiltered shells (at least 1), so no drawn shell stands for more than
// that many pixels of the fur's depth; 0 deeper, where that is not fewer
// than authored, or with either setting 0. Where it gives way the plan
// draws adaptiveShellCount's view-ray groups, but never fewer than the
// most prefiltered shells the depth limit allows (ceil(prefilterDepth /
// prefilterParallax)), so the choice is monotone in the depth; for the
// defaults and N < 36 that is the authored count. Presets that
// cannot be prefiltered (or either setting 0) keep adaptiveShellCount.
int prefilteredShellCount(const LodSettings& lod, int authored, double furDepthPixels);

// Shells 0..instances-1 can show; the trailing ones have alpha 0 for every
// texel (ramp alpha <= 0 at their height, or at every height of their group
// when fewer shells stand for the authored ones, or no diffuse alpha or mask
// at all). Interior invisible shells are kept: they still write depth. Trailing
// ones write depth too, which only matters to a caller that draws more into
// the same depth buffer afterwards (RendererDiagnostics::setSkipInvisible(false) then).
int visibleShellCount(const Preset& preset, int drawn, const ContentMaxima& maxima);

// The close-up rule (docs/preset-format.md, "Close-ups add shells"): where
// the fur's depth on screen is more than lod.maxPixelsPerShell per authored
// shell, ceil(depth / maxPixelsPerShell) shells, at most closeUpShellCap;
// otherwise the authored count, as also without the opacity correction (an
// added shell needs it to keep the look) or with maxPixelsPerShell 0.
// Continuous at the threshold and monotone in the depth.
int closeUpShellCount(const Preset& preset, double furDepthPixels);
// lod.maxShells, or 4 x authored at most 128; never under authored.
int closeUpShellCap(const LodSettings& lod, int authored);

// The LOD rule's whole choice at a fur depth for an adaptive preset: the
// prefiltered count where the preset can be prefiltered and that applies
// (its layers read by one drawn shell, stacked, from kStackedFromLayers on:
// the mesh's triangles drawn once), else the authored count (prefilterable presets) or
// adaptiveShellCount.
struct LodChoice {
    int drawn = 0;
    bool prefiltered = false;
    bool stacked = false;
    bool operator==(const LodChoice&) const = default;
};
LodChoice lodChoice(const Preset& preset, double furDepthPixels);

// The frame's shells. `meshBounds` (model space, posed) is every drawn
// part's, and decides culling: a bare part in view is drawn though the fur
// is not. `furredBounds` is the furred parts' alone (fur/mesh/fur_parts.hpp's
// furredBounds), and decides the fur's depth on screen (the close-up rule,
// the LOD rule) and whether the eye is outside the fur: a large bare prop
// (a ground, a room) around the eye adds no shells and keeps the hidden
// shells' clip. Grown by the fur's reach here.
ShellPlan planShells(const Preset& preset, const FrameParams& params, const Bounds& meshBounds,
                     const Bounds& furredBounds, const ContentMaxima& maxima, int viewportWidth,
                     int viewportHeight);

} // namespace fur
