#pragma once
// The per-frame constants of the fur model (docs/design.md, "The original demo" and "The fur model"),
// computed once on the CPU in double and shared by the GPU renderer and the tests, so both follow one
// definition.

#include <fur/preset/preset.hpp>

#include <glm/vec3.hpp>

namespace fur {

struct ShellFrame {
    int authored = 0;              // N
    int drawn = 0;                 // M
    double spacing = 0.0;          // thickness * N / M
    double layerDivisor = 0.0;     // M: layerCoeff = i / M
    double opacityExponent = 1.0;  // N / M (1 when correction is off or M = N)
    bool opacityCorrected = false; // M != N with the preset's opacity correction on
    // M < N corrected: each drawn shell composites its group of authored
    // shells (fur/shell_groups.hpp) instead of alpha^(N/M) alone.
    bool grouped = false;

    // Whether fragments take alpha^(N/M): corrected and not grouped (M > N).
    bool powerCorrected() const { return opacityCorrected && !grouped; }
    double phase = 0.0;        // 2 pi * wave time, wave time in [0, 1)
    double waveScaleNow = 0.0; // waveScale with the gust applied
    glm::dvec3 bend{0.0};      // normalised direction * strength * gust
    bool wind = false;         // any sway or bend at all
};

// Wraps t / period into [0, 1) in double: a session open for days animates
// exactly as in its first minute.
double wrappedPhase(double timeSeconds, double period);

// The original demo's gust: 1 - depth + depth * (sin(2 pi g) / 2 + 0.5),
// g the gust time in [0, 1) (demo: 0.4 .. 1.0).
double gustFactor(const WindSettings& wind, double timeSeconds);

// `shellCount` 0 means the authored count; otherwise clamped to
// [1, limits::kMaxLayers].
ShellFrame shellFrame(const Preset& preset, double timeSeconds, int shellCount);

// The largest distance any shell vertex can move from its base vertex, for a
// unit length factor: shell length plus sway, the wind's bend and the
// motion bend's longest (motion.maxBend, when motion is on).
double maxFurReach(const Preset& preset);

} // namespace fur
