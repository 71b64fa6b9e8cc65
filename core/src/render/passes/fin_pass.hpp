#pragma once
// The fin pass (render/gl/gpu_fins.hpp): quads standing on the mesh's
// edges, drawn before the shells, tested against the base mesh's depth and
// writing none, so the shells draw over them exactly as without fins (a
// shell in front of a fin blends over it). The pose's buffer textures bound
// for the mesh serve the fins' vertex copies too.

#include "render/passes/frame_setup.hpp"

namespace fur {

class FinPass : Pass {
public:
    // `shells`: the shell pass's features (shellFeatures), which the fins
    // share but for what a fin seen from the side cannot use.
    FinPass(RendererState& state, const FrameSetup& frame, const gl::ShellFeatures& shells);
    // Whether the preset has fins and the frame furred triangles to put them on.
    bool wanted() const;
    // Makes the fins' mesh and arrangement first where they are new.
    void draw(FrameStats& stats) const;

private:
    gl::ShellFeatures m_features;
};

} // namespace fur
