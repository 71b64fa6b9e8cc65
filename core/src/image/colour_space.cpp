#include <fur/image/colour_space.hpp>

#include <algorithm>
#include <cmath>

namespace fur {

double srgbToLinear(double encoded)
{
    // Above 1 (a ramp's brightening stop, a light's colour up to 16) the
    // curve goes on as it runs into 1; below 0 is black.
    const double c = std::max(encoded, 0.0);
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double linear)
{
    const double c = std::clamp(linear, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

glm::dvec3 srgbToLinear(const glm::dvec3& encoded)
{
    return {srgbToLinear(encoded.r), srgbToLinear(encoded.g), srgbToLinear(encoded.b)};
}

glm::dvec4 srgbToLinear(const glm::dvec4& encoded)
{
    return {srgbToLinear(glm::dvec3(encoded)), encoded.a};
}

} // namespace fur
