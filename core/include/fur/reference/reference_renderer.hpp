#pragma once
// The CPU reference renderer: the oracle for the GPU path. It draws the
// model fur::Renderer draws (DESIGN.md §3-§4) with plain, readable code in
// double precision, deriving the shells, their heights, the wind and the
// opacity correction from the preset by its own code; it shares with the
// renderer only the LOD rule's choice of a shell count (a policy, tested on
// its own) and the preset's colour ramp. It draws every shell: trimming and
// frustum culling are the renderer's savings and must not change the image.

#include <fur/mesh/mesh.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/render_types.hpp>
#include <fur/texture/material_textures.hpp>

namespace fur {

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
