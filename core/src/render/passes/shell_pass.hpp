#pragma once
// The shell pass: every shell in one instanced draw (one per material run
// with a mesh colour), instance 0 innermost, blended with the demo's
// glBlendFuncSeparate, culling off, depth LESS with depth write left on, no
// sorting; on a closed mesh the surface turned well away clipped
// (fur/render/hidden_shells.hpp). Fewer shells than authored composite their
// groups or read prefiltered layers; the probes take parts of it out.

#include "render/passes/frame_setup.hpp"

namespace fur {

class ShellPass : Pass {
public:
    // `shells`: shellFeatures(state, frame); the pass adds the packed read
    // and the probes.
    ShellPass(RendererState& state, const FrameSetup& frame, const gl::ShellFeatures& shells);
    void draw(FrameStats& stats) const;

private:
    gl::ShellFeatures m_features;
};

} // namespace fur
