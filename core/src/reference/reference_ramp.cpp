#include "reference/reference_ramp.hpp"

#include <cstddef>
#include <vector>

namespace fur::reference {

glm::dvec4 rampColour(const ColourRamp& ramp, double height)
{
    if (ramp.stops.empty())
        return glm::dvec4(1.0);
    // Insertion sort, stable: equal positions keep their list order.
    std::vector<ColourStop> s;
    for (const ColourStop& stop : ramp.stops) {
        std::size_t at = s.size();
        while (at > 0 && s[at - 1].position > stop.position)
            --at;
        s.insert(s.begin() + std::ptrdiff_t(at), stop);
    }
    if (!(height >= s.front().position)) // below the first stop, or NaN
        return s.front().rgba;
    if (height >= s.back().position)
        return s.back().rgba;
    // The last stop at or below the height, and the one after it (above it).
    std::size_t lower = 0;
    while (lower + 1 < s.size() && s[lower + 1].position <= height)
        ++lower;
    const ColourStop& a = s[lower];
    const ColourStop& b = s[lower + 1];
    double t = (height - a.position) / (b.position - a.position);
    switch (ramp.interpolation) {
    case RampInterpolation::Constant:
        return a.rgba;
    case RampInterpolation::Smooth:
        t = t * t * (3.0 - 2.0 * t);
        break;
    case RampInterpolation::Linear:
        break;
    }
    return a.rgba * (1.0 - t) + b.rgba * t;
}

} // namespace fur::reference
