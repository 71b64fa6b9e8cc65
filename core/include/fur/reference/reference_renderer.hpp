#pragma once
// The CPU reference renderer: the oracle for the GPU path. It draws the
// model fur::Renderer draws (docs/design.md, "The original demo" and "The
// fur model") with plain, readable code in double precision, deriving from
// the preset by its own code the shells, their heights, the wind, the
// opacity correction, the colour ramp (reference_ramp.hpp), the camera's
// view and projection and the lights' directions (reference_camera.hpp),
// the hair shading, skinning and morphing, grooming, strand shape and fins.
// It draws every shell: trimming, culling and the hidden-shell clip are the
// renderer's savings and must not change the image.
//
// What it shares with the code it judges, and why:
// - the inputs: the Preset as parsed (preset_io), the Mesh as loaded
//   (gltf_import, shapes) with its tangent frames (tangentFrames: the
//   mesh's own data, glTF's TANGENT or generated, as the GPU receives it),
//   the images as loaded (material_textures, base_colours), the Stage with
//   its environment's SH coefficients and their evaluation
//   (SphericalHarmonics::evaluate: the ambient as the stage defines it);
// - the LOD rule's count for adaptive frames (planShells, contentMaxima,
//   DeformationBounds for its bounds; prefilterable): a policy, tested on
//   its own, not a part of the image's maths;
// - the reference views (referenceViewFrame below: demoCamera and
//   turntable make the frame both are handed).

#include <fur/material/material_textures.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/render_types.hpp>

namespace fur {

// How close the GPU path must come to the reference. Both draw the same
// triangles at pixel centres, but the GPU rounds differently (llvmpipe
// rounds source colour and alpha to 8 bits before blending and each product
// separately, snaps vertices to sub-pixel fixed point, filters 8-bit
// textures with 8-bit weights), so the two never agree exactly.
//
// The oracle's measure (compareFurPixels, fur/image/image_metrics.hpp):
// over the pixels where either image differs from the background, a PSNR
// of at least kReferenceFurMatchDb and a 99.9th percentile of a pixel's
// largest channel difference of at most kReferenceFurMatchP999. The values
// sit about 2 dB and 3/255 outside what the demo presets measure on
// llvmpipe, and inside what a sway constant off by 3 % or the wind's phase
// off by 0.1 rad costs (docs/measurements.md, "The oracle's threshold": the
// mutations tried and their figures). The accuracy tests of the demo model
// (tests/gl/accuracy_test.cpp) and `fur check` hold the GPU to it.
inline constexpr double kReferenceFurMatchDb = 42.0;
inline constexpr double kReferenceFurMatchP999 = 12.0 / 255.0;

// The older measure, PSNR over the whole frame, which a frame that is
// mostly background inflates: what the other GPU-against-reference tests
// still hold the GPU to (docs/measurements.md, "The oracle's threshold").
inline constexpr double kReferenceMatchDb = 42.0;

// The views that threshold was measured in: the demo camera's direction at
// `distance` times its eye distance, the model turned `yaw` about +Z, the
// wind at `time`. The accuracy tests and `fur check` both use these.
struct ReferenceView {
    const char* name;
    double yaw;
    double time;
    double distance;
};
inline constexpr ReferenceView kReferenceViews[] = {
    {"demo", 0.0, 0.0, 1.0},
    {"turned", 0.9, 0.37, 1.0},
    {"close", 2.2, 5.1, 0.7},
};
// The frame of a reference view; `shellCount` as FrameParams::shellCount.
FrameParams referenceViewFrame(const ReferenceView& view, int shellCount = 0);

struct ReferenceOptions {
    int threads = 0; // 0: std::thread::hardware_concurrency()
    // Round every framebuffer write to k/255, as an RGBA8 target stores it
    // (the GPU path renders into RGBA8). Off keeps full double precision.
    bool quantizeFramebuffer = true;
};

// Renders one frame of `preset` on `mesh` with `textures` (empty images are
// neutral: white diffuse, opaque mask, unit length) at width x height, with
// the same camera, model matrix, time, shell count and background as
// Renderer::render. Returns RGBA, top row first. Mipmaps are not modelled:
// textures are sampled bilinearly with REPEAT at level 0.
Image renderReference(const Preset& preset, const Mesh& mesh, const MaterialTextures& textures,
                      const FrameParams& params, int width, int height, const ReferenceOptions& options = {});

} // namespace fur
