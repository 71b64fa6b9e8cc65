#pragma once
// The body's shadows (docs/shading.md, "Shadows cast by the body"): for each
// light of the stage that casts them, the posed mesh's shown triangles drawn
// from the light (render/passes/shadow_views.hpp) into one layer of a
// depth-only 2D array. Lit fur, the base and the bare parts then read it
// (fur.frag's shadowMapShares()). Frames without a shadowed light, and
// unlit presets, draw and allocate nothing here.

#include "render/passes/frame_setup.hpp"

namespace fur {

// Draws each shadowed light's map, then binds the maps on their unit and
// the frame's target again. The frame block (with the views) must be bound.
class ShadowPass : Pass {
public:
    ShadowPass(RendererState& state, const FrameSetup& frame) : Pass(state, frame) {}
    void draw(FrameStats& stats) const;
};

} // namespace fur
