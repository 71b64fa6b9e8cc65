#pragma once
// The triplanar projection for the CPU reference (docs/meshes.md,
// "Triplanar projection"), by the reference's own code: each vertex's
// three plane shares, and a plane's UV. modules/triplanar.glsl is the GPU's.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace fur::reference {

// A plane whose share of a normal falls under this gives way to the others
// (the definition's cutoff: docs/meshes.md).
constexpr double kTriplanarCutoff = 0.05;

// The three axis planes' shares for a rest normal: |n_k|^sharpness over
// their sum, less the cutoff, made to sum to 1 again; a zero normal shares
// equally.
glm::dvec3 triplanarWeights(const glm::dvec3& normal, double sharpness);

// Plane k's coordinates of a point: plane 0 faces x and reads (y, z),
// plane 1 faces y and reads (x, z), plane 2 faces z and reads (x, y). The
// same picks apply to a point's derivatives.
glm::dvec2 planeCoordinates(const glm::dvec3& p, int plane);

} // namespace fur::reference
