#pragma once
// The base pass: the furred triangles themselves, diffuse x ramp(0) (lit: by
// Lambert under the stage), depth written, back faces culled, before any
// shell. And the bare parts' pass: the parts without fur in their material's
// colour, lit whatever the fur's shading.

#include "render/passes/frame_setup.hpp"

namespace fur {

// The features of the base programs: the pose, the checks, the lighting.
gl::ShellFeatures baseFeatures(const RendererState& state, const FrameSetup& frame);

class BasePass : Pass {
public:
    BasePass(RendererState& state, const FrameSetup& frame) : Pass(state, frame) {}
    void draw(FrameStats& stats) const;
};

// Leaves unit 0 holding what the shells read there (the preset's diffuse
// where the diffuse is not the mesh's).
class BarePartsPass : Pass {
public:
    BarePartsPass(RendererState& state, const FrameSetup& frame) : Pass(state, frame) {}
    void draw(FrameStats& stats) const;
};

} // namespace fur
