#pragma once
// What fur bench and the tests look into, beside what a frame draws: the
// shell pass's probes, the shader's checks, the switches that measure what
// skipping saves, and the upload counters. Not for drawing: a host that only
// shows fur needs fur/render/renderer.hpp alone.

#include <fur/image/image.hpp>
#include <fur/render/renderer.hpp>

#include <cstddef>

namespace fur {

// Where a shell fragment's time goes (fur bench, docs/benchmarks.md): each
// switch takes one part of the shell pass out, so the frame's time shows
// what that part costs. Diagnostics, not looks: noDiffuseRead, noMaskRead,
// noDepthTest and noVertexWind change the image everywhere, cullBackFaces
// past the outline, unpackedReads nowhere, drawHiddenShells by at most a few
// 1/255 steps at a few pixels. Off (the default) draws as always.
// noDiffuseRead and noMaskRead apply to plain shells (not grouped, lit or
// shaped) and keep the two textures apart; unpackedReads applies wherever
// the packed read would.
struct ShellPassProbe {
    bool noDiffuseRead = false; // the ramp's colour alone: no diffuse texture read
    bool noMaskRead = false;    // alpha x 0.5 for the mask's red: no strand mask read
    bool noDepthTest = false;   // shells neither tested against depth nor writing it
    bool noVertexWind = false;  // the wind's vertex maths off (the shells stand still)
    bool cullBackFaces = false; // shells of back-facing triangles not drawn
    // The diffuse and the mask read from their own textures even where one
    // packed texture holds both (render/packed_shell_texels.hpp).
    bool unpackedReads = false;
    // The shells hidden behind a closed mesh drawn too, as before they were
    // clipped (fur/render/hidden_shells.hpp).
    bool drawHiddenShells = false;
    // The fur's shadow pass (render/passes/fur_shadow_pass.hpp) without its
    // caster shells' depth (the start), or without their coverage: each map
    // only cleared.
    bool noFurShadowStart = false;
    bool noFurShadowCoverage = false;
    bool operator==(const ShellPassProbe&) const = default;
};

// Checks of the fur shader for tests (tests/stress): with flagNonFinite the
// frame shows only the fragments whose colour is not finite before the
// final clamp (which hides a NaN from any image: GLSL leaves clamp of NaN
// undefined, llvmpipe returns a bound), in magenta (1, 0, 1); every other
// fragment leaves the target as it was, and the base pass writes transparent
// black. injectNaN is the mutation that shows the check sees one: a NaN made
// at run time in every fragment's green. Off (the default) draws as always;
// the user's frame is always clamped.
struct ShaderChecks {
    bool flagNonFinite = false;
    bool injectNaN = false;
    bool operator==(const ShaderChecks&) const = default;
};

// How many uploads have happened (mesh, texture): tests check that a
// parameter change uploads nothing.
struct UploadCounts {
    int meshes = 0;
    int textures = 0;
    // The authored shells' colours that fewer drawn shells composite
    // (fur/shell_groups.hpp): one per change of ramp or authored count.
    int shellColours = 0;
    // The index buffer arranged for another choice of parts without fur
    // (FrameParams::bareParts): one per change of that choice.
    int partArrangements = 0;
    // Rectangles of a painted map written in place (updatePaintedMap).
    int regions = 0;
    // The fins' doubled vertices (once per mesh, on its first frame with
    // fins) and their triangles (once per arrangement of parts).
    int finMeshes = 0;
    int finArrangements = 0;
    // The UV islands' sizes (attribute 11): once per mesh, on its first
    // frame tiled by real size; never for a mesh no such preset draws.
    int islandSizes = 0;
    // Prefiltered shells' arrays (fur/render/prefiltered_shells.hpp): one
    // per drawn count, made again only when the diffuse, the mask, the ramp
    // or the authored count change.
    int prefilteredLayers = 0;
    // The diffuse and mask packed in one texture for the shells' single
    // read (plain, lit, grouped): made again when either changes, where
    // they pack.
    int packedTexels = 0;
    // The mask's line means for the light through the fur (docs/shading.md):
    // made on the first self-shadowed frame after the mask changes.
    int coverageLines = 0;
    // The environment's image for the backdrop: once per image shown (the
    // stage's environment, sharp or blurred), never for the colour.
    int backdrops = 0;
    // The body's shadow maps (docs/shading.md): made on the first frame
    // with a shadowed light, again only for a new size or more lights.
    int shadowMaps = 0;
    // ... and the fur's (its depth and opacity layers), at the same times.
    int furShadowMaps = 0;
    // The colour textures' sRGB copies that lit frames read (linear light,
    // docs/shading.md): made on the first lit frame after the textures or
    // the mesh change, or the mipmaps are switched.
    int linearColours = 0;
    // Bytes written to the programs' uniform blocks (FurFrame, FurMaterial,
    // FurPass): a block is written only when its contents change.
    std::size_t uniformBlockBytes = 0;
};

// The switches of one renderer; a handle, cheap to make where it is used:
// fur::diagnostics(renderer).setShellPassProbe(probe).
class RendererDiagnostics {
public:
    explicit RendererDiagnostics(Renderer& renderer) : m_renderer(renderer) {}

    // Draws the shells one instance per draw call instead of one instanced
    // draw (for the benchmark's comparison; the image must be identical).
    void setSeparateShellDraws(bool separate);
    // Trimming of invisible shells and culling of fur outside the view are
    // on by default; off draws everything, to measure what skipping saves
    // (the image is the same either way).
    void setSkipInvisible(bool skip);
    void setShellPassProbe(const ShellPassProbe& probe);
    void setShaderChecks(const ShaderChecks& checks);
    // Counts the samples the shell pass writes (an occlusion query, read
    // back at the end of the frame, so it stalls the pipeline):
    // FrameStats::shellFragments.
    void setCountShellFragments(bool count);
    // The last frame's body shadow map of the stage's light `light`
    // (docs/shading.md, "Shadows cast by the body"), for a person to look
    // at: its depth from the light, 0 at the light's end of the map, 1 at
    // the far end and where nothing casts; `size` texels square (each the
    // map's texel nearest its centre), one channel, the first row the map's
    // top. Empty where that light cast nothing in the last frame drawn.
    Image shadowMap(int light, int size = 256) const;
    // The side of one texel of that map, in world units (0 where the light
    // cast nothing in the last frame drawn): what the map was fitted to.
    double shadowMapTexel(int light) const;

private:
    Renderer& m_renderer;
};

inline RendererDiagnostics diagnostics(Renderer& renderer)
{
    return RendererDiagnostics(renderer);
}

UploadCounts uploadCounts(const Renderer& renderer);

} // namespace fur
