#pragma once
// What the body's shadows are in the CPU reference (docs/shading.md,
// "Shadows cast by the body"): whether the ray from a point towards a light
// meets any shown triangle of the posed mesh, in double, by the core's
// picking hierarchy (fur/mesh/mesh_picker.hpp: the brush's, tested against
// brute force; the GPU renderer never uses it). The GPU estimates it with
// shadow maps.

#include <fur/mesh/mesh_picker.hpp>

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace fur::reference {

class MeshOccluder {
public:
    using Triangle = std::array<glm::dvec3, 3>;
    // The triangles in the frame's world (from the mesh origin).
    explicit MeshOccluder(const std::vector<Triangle>& triangles);

    // Whether the ray p + t d (d any length > 0) meets a triangle, from
    // either side, further than selfDistance() from p.
    bool blocked(const glm::dvec3& p, const glm::dvec3& d) const;
    // A distance below which a hit is the point's own surface: a millionth
    // of the triangles' extent.
    double selfDistance() const { return m_selfDistance; }

private:
    MeshPicker m_picker;
    double m_selfDistance = 0.0;
};

} // namespace fur::reference
