#pragma once
// The colour of the fur along its height: the original demo's start/end
// colours generalised to any number of stops.

#include <glm/vec4.hpp>

#include <vector>

namespace fur {

enum class RampInterpolation {
    Linear,   // mix between neighbouring stops (the original demo with stops at 0 and 1)
    Constant, // each stop holds until the next one
    Smooth,   // smoothstep between neighbouring stops
};

struct ColourStop {
    double position = 0.0; // height along the fur, [0, 1]
    glm::dvec4 rgba{1.0};  // values above 1 are legal (brightening)

    bool operator==(const ColourStop&) const = default;
};

struct ColourRamp {
    std::vector<ColourStop> stops;
    RampInterpolation interpolation = RampInterpolation::Linear;

    bool operator==(const ColourRamp&) const = default;

    // Colour at height t. Deterministic for any stop list:
    // - stops are taken in order of position, ties kept in list order
    //   (a stable sort), so unsorted input gives the same result as sorted;
    // - below the first stop or above the last the end colour holds;
    // - at coincident stops the value jumps: t below the shared position takes
    //   the first of them, t at or above takes the last;
    // - no stops gives white (1,1,1,1), one stop gives that colour everywhere.
    // With stops (0, a) and (1, b), Linear equals mix(a, b, t) as in the demo.
    glm::dvec4 sample(double t) const;

    // Stops in the order sample() uses them.
    std::vector<ColourStop> sortedStops() const;

    // The original demo's two-stop ramp.
    static ColourRamp twoStop(const glm::dvec4& start, const glm::dvec4& end);
};

// The ramp a lit preset is lit with (linear light, docs/shading.md): every
// stop's RGB decoded from sRGB, alpha as it is, interpolated between the
// decoded stops.
ColourRamp linearRamp(const ColourRamp& ramp);

constexpr int kMaxRampStops = 16; // what the shader's uniform arrays hold

} // namespace fur
