#pragma once
// The fur's own shadow (docs/shading.md, "Shadows cast by the fur"): a deep
// opacity map per shadowed light (Yuksel and Keyser, "Deep Opacity Maps",
// 2008), drawn after the body's maps with the same views. First the
// outermost shell's depth from the light (every shell drawn, depth only:
// where the fur begins along each of the light's rays), then every shell's
// coverage added into four opacity layers that follow it (at half the
// start's side: furOpacitySize): layer k holds the optical depth of the
// coverage met within (2^k) x the first layer's depth behind that start.
// A receiver (fur.frag's furShadowShare()) reads
// the optical depth where the light's ray leaves its own coat, between the
// layers linearly, and keeps exp(-that) of the light. Drawn only where the
// body's maps are (lit presets, shadowed lights): other frames draw and
// allocate nothing here.

#include "render/passes/frame_setup.hpp"

namespace fur {

// Draws each shadowed light's fur maps, then binds them on their units and
// the frame's target again. The frame block must be bound.
class FurShadowPass : Pass {
public:
    FurShadowPass(RendererState& state, const FrameSetup& frame) : Pass(state, frame) {}
    void draw(FrameStats& stats) const;
};

// The caster's features: the frame's shells as drawn (pose, placement,
// strand, tiling), plain and unlit; `caster` 1 for the depth, 2 for the
// coverage (gl::ShellFeatures::furCaster).
gl::ShellFeatures furCasterFeatures(const RendererState& state, const FrameSetup& frame, int caster);

} // namespace fur
