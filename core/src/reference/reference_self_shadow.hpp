#pragma once
// Light through the fur for the CPU reference (docs/shading.md, "Light
// through the fur"), by the reference's own code: the path from a lit
// strand fragment towards each light, traced through the fur's coverage in
// fine steps, in double. fur.frag's selfShadow() is the GPU's estimate.

#include "reference/reference_lighting.hpp"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <functional>

namespace fur::reference {

// The definition's: a light nearer the surface's horizon than this cosine
// crosses the fur as if it were at it.
constexpr double kGrazingCos = 0.2;

// Steps of the climb from h to the tips (midpoint rule): the reference's
// integral, far finer than the GPU's 4 samples.
constexpr int kSelfShadowSteps = 64;

// The fur's coverage at a tiled UV and a height in [0, 1).
using Coverage = std::function<double(const glm::dvec2& uv, double h)>;

// Per light of the frame, the share that reaches a strand fragment at tiled
// UV `uv` with the lit varyings `v` (its world point, normal, fur length,
// height): 1 - strength (1 - T), T = exp(-density / cos x the integral over
// h' in [h, 1] of the coverage at uv + uvPerWorld (run (h' - h))), run the
// light's direction less its normal part, times the fur length over cos.
// `uvPerWorld` the triangle's rows (reference_raster.hpp).
glm::dvec4 lightThroughFur(const LitFrame& frame, const LitVaryings& v, const glm::dvec2& uv,
                           const glm::dvec3 (&uvPerWorld)[2], const Coverage& coverage);

} // namespace fur::reference
