#pragma once
// Picking on the CPU: a bounding-volume hierarchy over a mesh's triangles,
// for the comb brush (the ray under the cursor, the triangles under the
// brush). Built once per pose in double precision; queries are read-only.

#include <glm/vec3.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace fur {

struct PickHit {
    std::uint32_t triangle = 0; // index into the index list / 3
    double distance = 0.0;      // along the ray, in units of its direction's length
    // Weights of the triangle's corners 0, 1, 2 at the hit (sum 1).
    glm::dvec3 barycentric{1.0, 0.0, 0.0};
    glm::dvec3 position{0.0};
};

class MeshPicker {
public:
    // `positions` as the triangles are to be picked (a posed mesh's posed
    // ones); `indices` triangles. Degenerate triangles are kept (a ray
    // never hits them).
    MeshPicker(std::vector<glm::dvec3> positions, const std::vector<std::uint32_t>& indices);

    // The nearest triangle the ray origin + t direction (t in (0, maxDistance])
    // meets, both sides counted, or none. Edges and corners count as inside
    // (a ray through a shared edge or vertex hits).
    std::optional<PickHit> pick(const glm::dvec3& origin, const glm::dvec3& direction,
                                double maxDistance = std::numeric_limits<double>::infinity()) const;

    // Every triangle the ray origin + t direction (t > 0) meets, both sides
    // counted, each handed to `visit` once, in no particular order.
    template <class Visit>
    void forEachHit(const glm::dvec3& origin, const glm::dvec3& direction, Visit&& visit) const
    {
        std::vector<std::uint32_t> met;
        trianglesMet(origin, direction, met);
        for (const std::uint32_t t : met)
            if (const std::optional<PickHit> hit =
                    intersect(origin, direction, m_positions[m_indices[t * 3]],
                              m_positions[m_indices[t * 3 + 1]], m_positions[m_indices[t * 3 + 2]])) {
                PickHit h = *hit;
                h.triangle = t;
                visit(h);
            }
    }

    // Every triangle with a point within `radius` of `centre`, appended to `out`.
    void trianglesNear(const glm::dvec3& centre, double radius, std::vector<std::uint32_t>& out) const;

    // Moller-Trumbore in double for one triangle, as pick() tests each:
    // the brute-force check the tests compare the hierarchy with.
    static std::optional<PickHit> intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                            const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

    std::size_t triangleCount() const { return m_triangles.size(); }
    const std::vector<glm::dvec3>& positions() const { return m_positions; }
    const std::vector<std::uint32_t>& indices() const { return m_indices; }

private:
    struct Node {
        glm::dvec3 min{0.0}, max{0.0};
        std::uint32_t first = 0; // leaf: into m_triangles; inner: the right child (left is next)
        std::uint32_t count = 0; // triangles in a leaf, 0 for an inner node
    };
    std::uint32_t build(std::uint32_t first, std::uint32_t count, std::vector<glm::dvec3>& centroids);
    template <class Limit, class Leaf>
    void visitLeavesMet(const glm::dvec3& origin, const glm::dvec3& direction, Limit&& limit,
                        Leaf&& leaf) const;
    // The triangles in the leaves whose boxes the ray meets (forEachHit tests each).
    void trianglesMet(const glm::dvec3& origin, const glm::dvec3& direction,
                      std::vector<std::uint32_t>& out) const;

    std::vector<glm::dvec3> m_positions;
    std::vector<std::uint32_t> m_indices;
    std::vector<std::uint32_t> m_triangles; // triangle numbers, leaves' runs
    std::vector<Node> m_nodes;
};

} // namespace fur
