#pragma once
// The colour ramp at a height, by the reference's own code from the
// preset's stops (docs/preset-format.md): stops in order of position, ties
// in list order; the end colours hold beyond the ends; at stops sharing a
// position the colour jumps from the first of them (below) to the last (at
// and above); linear, constant or smoothstep between neighbours; no stops:
// white.

#include <fur/preset/colour_ramp.hpp>

#include <glm/vec4.hpp>

namespace fur::reference {

glm::dvec4 rampColour(const ColourRamp& ramp, double height);

} // namespace fur::reference
