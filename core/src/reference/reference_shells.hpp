#pragma once
// Which shells the reference draws, where they lie and how their alpha is
// corrected, derived from the preset by the reference's own code (DESIGN.md
// §3-§4), not by the shell planning the GPU renderer uses: a mistake there
// then shows as a difference between the two instead of passing both.

#include <fur/preset/preset.hpp>

#include <glm/vec3.hpp>

#include <utility>
#include <vector>

namespace fur::reference {

enum class ShellAlpha {
    Plain,  // the authored count, or correction off: alpha as the ramp and mask give it
    Power,  // more shells than authored: 1 - (1 - a)^(N/M)
    Groups, // fewer shells than authored: each composites its authored shells
};

struct ShellSet {
    int authored = 0; // N
    int drawn = 0;    // M
    ShellAlpha alpha = ShellAlpha::Plain;
    double exponent = 1.0; // N / M for Power
    // Groups: drawn shell k stands for authored shells [first, last] (inclusive).
    std::vector<std::pair<int, int>> groups;

    // Height of drawn shell k along the normal, per unit hair length: the
    // fur's full length N * thickness sampled by M shells, the first one
    // spacing above the surface.
    double offset(int k, double thickness) const { return (k + 1) * thickness * authored / drawn; }
    // The ramp and wind coordinate of drawn shell k (the demo's layerCoeff).
    double layerCoefficient(int k) const { return double(k) / drawn; }
};

// `drawn` is M, already resolved (the authored count, an override, or the
// LOD rule's count); it is clamped to [1, 256].
ShellSet shellSet(const Preset& preset, int drawn);

// The wind at one time: the original demo's sway (phase and amplitude with
// the gust) and the directional bend.
struct WindState {
    bool moving = false;
    double phase = 0.0;     // radians
    double amplitude = 0.0; // waveScale x gust
    glm::dvec3 bend{0.0};   // unit direction x strength x gust
};
WindState windAt(const WindSettings& wind, double timeSeconds);

// The demo's shell vertex: `p` (relative to the mesh centre) moved `height`
// along `normal`, swayed by the demo's three sines with the height weight
// pow(layerCoefficient, stiffness) x hairLength, and bent.
glm::dvec3 shellPoint(const glm::dvec3& p, const glm::dvec3& normal, double hairLength, double height,
                      double layerCoefficient, const WindState& wind, double stiffness);

} // namespace fur::reference
