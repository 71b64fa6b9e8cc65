#pragma once
// Linear light for the CPU reference (docs/shading.md, "Linear light"), by
// its own code: the sRGB curve of IEC 61966-2-1 in double, the decoded
// ramp, and what a lit frame's textures hold once decoded.

#include <fur/preset/colour_ramp.hpp>

#include <glm/vec3.hpp>

namespace fur::reference {

// Encoded to linear; at and above 1 the curve's power law goes on, below 0 black.
double decodedSrgb(double encoded);
glm::dvec3 decodedSrgb(const glm::dvec3& encoded);
// Linear [0, 1] to encoded [0, 1] (clamped first).
double encodedSrgb(double linear);
// Every stop's RGB decoded, alpha kept.
ColourRamp decodedRamp(const ColourRamp& ramp);

} // namespace fur::reference
