#pragma once
// The environment as the frame's backdrop (fur/lighting/environment_backdrop.hpp,
// shaders/backdrop.frag): one triangle over the cleared target, before the
// base, for lit presets whose stage shows it. Frames that show the colour
// draw nothing here and build nothing.

#include "render/renderer_state.hpp"

#include <fur/render/render_types.hpp>

namespace fur {

// Whether `params` show the environment behind the fur of `preset` in
// `target` (not empty) with a mesh loaded (`hasMesh`: the stage's frame
// stands on its up axis).
bool showsBackdrop(const Preset& preset, const FrameParams& params, const RenderTarget& target, bool hasMesh);

// Draws the backdrop into `target` (bound, its viewport set, just cleared),
// uploading the stage's image first when it is not the one on the GPU.
void drawBackdrop(RendererState& state, const FrameParams& params, const RenderTarget& target,
                  FrameStats& stats);

} // namespace fur
