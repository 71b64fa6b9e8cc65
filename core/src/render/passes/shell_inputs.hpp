#pragma once
// What the shell pass and the fin pass share: the features that say where a
// vertex goes at a height and how it is shaded, and the blending both draw
// with (the demo's glBlendFuncSeparate).

#include "render/passes/frame_setup.hpp"

namespace fur {

// The shells' features before the pass's own choices (the packed read and
// the probes, render/passes/shell_pass.hpp).
gl::ShellFeatures shellFeatures(const RendererState& state, const FrameSetup& frame);

// Culling off, blended over what is there, depth as the base left it.
void beginShellBlending();

} // namespace fur
