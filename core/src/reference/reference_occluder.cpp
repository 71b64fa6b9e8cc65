#include "reference/reference_occluder.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fur::reference {

namespace {

constexpr std::uint32_t kLeafTriangles = 4;

glm::dvec3 centroid(const MeshOccluder::Triangle& t)
{
    return (t[0] + t[1] + t[2]) / 3.0;
}

// Moeller and Trumbore's test, both sides: the hit's t, or -1.
double hitDistance(const MeshOccluder::Triangle& tri, const glm::dvec3& p, const glm::dvec3& d)
{
    const glm::dvec3 e1 = tri[1] - tri[0];
    const glm::dvec3 e2 = tri[2] - tri[0];
    const glm::dvec3 q = glm::cross(d, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-300)
        return -1.0; // along the triangle's plane: it cannot hide a point from the light
    const double inv = 1.0 / det;
    const glm::dvec3 s = p - tri[0];
    const double u = glm::dot(s, q) * inv;
    if (u < 0.0 || u > 1.0)
        return -1.0;
    const glm::dvec3 r = glm::cross(s, e1);
    const double v = glm::dot(d, r) * inv;
    if (v < 0.0 || u + v > 1.0)
        return -1.0;
    return glm::dot(e2, r) * inv;
}

// Whether the ray meets the box (slabs) at some t in (tMin, infinity).
bool meetsBox(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& p, const glm::dvec3& inverse,
              double tMin)
{
    double near = tMin, far = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        double t0 = (lo[a] - p[a]) * inverse[a];
        double t1 = (hi[a] - p[a]) * inverse[a];
        if (std::isnan(t0) || std::isnan(t1)) { // along the slab's plane: inside it or not
            if (p[a] < lo[a] || p[a] > hi[a])
                return false;
            continue;
        }
        if (t0 > t1)
            std::swap(t0, t1);
        near = std::max(near, t0);
        far = std::min(far, t1);
        if (near > far)
            return false;
    }
    return true;
}

} // namespace

MeshOccluder::MeshOccluder(std::vector<Triangle> triangles) : m_triangles(std::move(triangles))
{
    if (m_triangles.empty())
        return;
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const Triangle& t : m_triangles)
        for (const glm::dvec3& v : t) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    m_selfDistance = 1e-6 * std::max(glm::length(hi - lo), 1e-300);
    m_nodes.reserve(2 * m_triangles.size() / kLeafTriangles + 2);
    m_nodes.push_back({});
    build(0, 0, std::uint32_t(m_triangles.size()));
}

void MeshOccluder::build(std::uint32_t at, std::uint32_t first, std::uint32_t count)
{
    Node node;
    node.lo = glm::dvec3(std::numeric_limits<double>::infinity());
    node.hi = glm::dvec3(-std::numeric_limits<double>::infinity());
    for (std::uint32_t i = first; i < first + count; ++i)
        for (const glm::dvec3& v : m_triangles[i]) {
            node.lo = glm::min(node.lo, v);
            node.hi = glm::max(node.hi, v);
        }
    if (count <= kLeafTriangles) {
        node.first = first;
        node.count = count;
        m_nodes[at] = node;
        return;
    }
    // Split at the median centroid along the box's longest side: each level
    // halves the triangles, so the tree is at most 32 deep.
    const glm::dvec3 size = node.hi - node.lo;
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
    const auto begin = m_triangles.begin() + std::ptrdiff_t(first);
    const std::uint32_t half = count / 2;
    std::nth_element(
        begin, begin + half, begin + std::ptrdiff_t(count),
        [axis](const Triangle& a, const Triangle& b) { return centroid(a)[axis] < centroid(b)[axis]; });
    node.first = std::uint32_t(m_nodes.size());
    node.count = 0;
    m_nodes[at] = node;
    m_nodes.push_back({});
    m_nodes.push_back({});
    build(node.first, first, half);
    build(node.first + 1, first + half, count - half);
}

bool MeshOccluder::blocked(const glm::dvec3& p, const glm::dvec3& d) const
{
    if (m_triangles.empty())
        return false;
    const double tMin = m_selfDistance / std::max(glm::length(d), 1e-300);
    const glm::dvec3 inverse = 1.0 / d;
    std::uint32_t stack[72]; // two a level of at most 32, and the root
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = m_nodes[stack[--top]];
        if (!meetsBox(node.lo, node.hi, p, inverse, tMin))
            continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                if (hitDistance(m_triangles[i], p, d) > tMin)
                    return true;
            continue;
        }
        stack[top++] = node.first;
        stack[top++] = node.first + 1;
    }
    return false;
}

} // namespace fur::reference
