#include "reference/reference_colour.hpp"

#include <algorithm>
#include <cmath>

namespace fur::reference {

namespace {

// The standard's constants: the linear segment's slope and where the two
// pieces meet, the power law's offset and exponent.
constexpr double kSlope = 12.92;
constexpr double kEncodedKnee = 0.04045;
constexpr double kLinearKnee = 0.0031308;
constexpr double kOffset = 0.055;
constexpr double kGamma = 2.4;

} // namespace

double decodedSrgb(double encoded)
{
    if (!(encoded > 0.0))
        return 0.0;
    if (encoded <= kEncodedKnee)
        return encoded / kSlope;
    return std::exp(kGamma * std::log((encoded + kOffset) / (1.0 + kOffset)));
}

glm::dvec3 decodedSrgb(const glm::dvec3& encoded)
{
    return {decodedSrgb(encoded.x), decodedSrgb(encoded.y), decodedSrgb(encoded.z)};
}

double encodedSrgb(double linear)
{
    const double c = std::clamp(linear, 0.0, 1.0);
    if (c <= kLinearKnee)
        return c * kSlope;
    return (1.0 + kOffset) * std::exp(std::log(c) / kGamma) - kOffset;
}

ColourRamp decodedRamp(const ColourRamp& ramp)
{
    ColourRamp out = ramp;
    for (ColourStop& s : out.stops)
        for (int c = 0; c < 3; ++c)
            s.rgba[c] = decodedSrgb(s.rgba[c]);
    return out;
}

} // namespace fur::reference
