#pragma once
// The CPU reference renderer: the oracle for the GPU path. It draws the
// model fur::Renderer draws (docs/design.md, "The original demo" and "The fur model") with plain, readable
// code in double precision, deriving the shells, their heights, the wind and the opacity correction from the
// preset by its own code; it shares with the renderer only the LOD rule's choice of a shell count (a policy,
// tested on its own) and the preset's colour ramp. It draws every shell: trimming and frustum culling are the
// renderer's savings and must not change the image.

#include <fur/material/material_textures.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/render_types.hpp>

namespace fur {

// How close the GPU path must come to the reference, as tested (tests/gl,
// accuracy_test.cpp) and checked by `fur check`: both draw the same
// triangles at pixel centres, but the GPU rounds differently (llvmpipe rounds
// source colour and alpha to 8 bits before blending and each product
// separately, snaps vertices to sub-pixel fixed point, filters 8-bit
// textures with 8-bit weights). Measured on llvmpipe (Mesa 22.3, 256x256):
// 44.8 dB (leopard, box, close) to 56.6 dB (moss, sphere); a wrong formula
// (ramp, phase, blend, shell offset) costs 15-30 dB. 42 dB keeps about 3 dB
// of room for other drivers' rounding.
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
