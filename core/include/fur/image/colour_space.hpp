#pragma once
// The sRGB transfer function (IEC 61966-2-1), for lighting in linear light
// (docs/shading.md, "Linear light"): a lit preset's colours are decoded
// where they enter the frame (textures, the ramp, lights, the hemisphere)
// and the frame is encoded once, after its float target's blend. Unlit
// presets never meet it: the original demo has no colour management.

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace fur {

// Encoded to linear: [0, 1] by the standard's curve, above 1 the same
// curve continued (colours that brighten), below 0 black.
double srgbToLinear(double encoded);
// Linear to encoded, clamped to [0, 1].
double linearToSrgb(double linear);

glm::dvec3 srgbToLinear(const glm::dvec3& encoded);
// RGB decoded, alpha (coverage, not colour) as it is.
glm::dvec4 srgbToLinear(const glm::dvec4& encoded);

// What an image slot's values are: colours encoded for a display (the sRGB
// curve), or linear values (a high dynamic range image always is).
enum class ColourSpace {
    Srgb,
    Linear,
};

} // namespace fur
