#pragma once
// What the body's shadows are in the CPU reference (docs/shading.md,
// "Shadows cast by the body"): whether the ray from a point towards a light
// meets any shown triangle of the posed mesh, by the reference's own
// intersection code (a bounding volume hierarchy over the triangles and a
// ray-triangle test), in double. The GPU estimates it with shadow maps.

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace fur::reference {

class MeshOccluder {
public:
    using Triangle = std::array<glm::dvec3, 3>;
    // The triangles in the frame's world (from the mesh origin).
    explicit MeshOccluder(std::vector<Triangle> triangles);

    // Whether the ray p + t d, t > tMin (d any length > 0; t in its units),
    // meets a triangle, from either side.
    bool blocked(const glm::dvec3& p, const glm::dvec3& d) const;
    // A distance below which a hit is the point's own surface: a millionth
    // of the triangles' extent.
    double selfDistance() const { return m_selfDistance; }
    bool empty() const { return m_triangles.empty(); }

private:
    struct Node {
        glm::dvec3 lo, hi;
        std::uint32_t first = 0, count = 0; // a leaf's triangles; count 0: children at first, first + 1
    };
    void build(std::uint32_t at, std::uint32_t first, std::uint32_t count);

    std::vector<Triangle> m_triangles;
    std::vector<Node> m_nodes;
    double m_selfDistance = 0.0;
};

} // namespace fur::reference
