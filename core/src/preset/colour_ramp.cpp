#include <fur/preset/colour_ramp.hpp>

#include <fur/image/colour_space.hpp>

#include <algorithm>

namespace fur {

std::vector<ColourStop> ColourRamp::sortedStops() const
{
    std::vector<ColourStop> sorted = stops;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const ColourStop& a, const ColourStop& b) { return a.position < b.position; });
    return sorted;
}

glm::dvec4 ColourRamp::sample(double t) const
{
    if (stops.empty())
        return glm::dvec4(1.0);
    const std::vector<ColourStop> s = sortedStops();
    if (!(t >= s.front().position)) // also catches NaN
        return s.front().rgba;
    if (t >= s.back().position)
        return s.back().rgba;
    // First stop strictly above t: t lies in [s[hi-1].position, s[hi].position).
    // Coincident stops make an empty interval, which upper_bound skips, so the
    // last of the tied stops is the left end: the jump described in the header.
    const auto above = std::upper_bound(s.begin(), s.end(), t,
                                        [](double v, const ColourStop& stop) { return v < stop.position; });
    const ColourStop& a = *(above - 1);
    const ColourStop& b = *above;
    const double span = b.position - a.position; // > 0 by construction
    double f = (t - a.position) / span;
    switch (interpolation) {
    case RampInterpolation::Constant:
        return a.rgba;
    case RampInterpolation::Smooth:
        f = f * f * (3.0 - 2.0 * f);
        break;
    case RampInterpolation::Linear:
        break;
    }
    return a.rgba + (b.rgba - a.rgba) * f;
}

ColourRamp ColourRamp::twoStop(const glm::dvec4& start, const glm::dvec4& end)
{
    return ColourRamp{{ColourStop{0.0, start}, ColourStop{1.0, end}}, RampInterpolation::Linear};
}

ColourRamp linearRamp(const ColourRamp& ramp)
{
    ColourRamp linear = ramp;
    for (ColourStop& stop : linear.stops)
        stop.rgba = srgbToLinear(stop.rgba);
    return linear;
}

} // namespace fur
