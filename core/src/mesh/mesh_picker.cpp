#include <fur/mesh/mesh_picker.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fur {

namespace {

constexpr std::uint32_t kLeafSize = 4;

// The slab test of a ray against a box, boxes grown by a hair so that a
// ray along a face or an edge is not lost to rounding.
bool rayMeetsBox(const glm::dvec3& origin, const glm::dvec3& inverse, const glm::dvec3& lo,
                 const glm::dvec3& hi, double maxDistance)
{
    double near = 0.0, far = maxDistance;
    for (int a = 0; a < 3; ++a) {
        const double pad = 1e-12 * (std::abs(lo[a]) + std::abs(hi[a]) + 1e-300);
        double t0 = (lo[a] - pad - origin[a]) * inverse[a];
        double t1 = (hi[a] + pad - origin[a]) * inverse[a];
        if (std::isnan(t0) || std::isnan(t1)) {
            // Direction 0 along this axis (0 x inf): inside the slab or not.
            if (origin[a] < lo[a] - pad || origin[a] > hi[a] + pad)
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

double boxDistanceSquared(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi)
{
    const glm::dvec3 d = glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0));
    return glm::dot(d, d);
}

// The point of triangle abc nearest to p (Ericson, Real-Time Collision
// Detection, 5.1.5).
glm::dvec3 closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c)
{
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return a;
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return a + ab * (d1 / (d1 - d3));
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double denominator = va + vb + vc;
    if (!(std::abs(denominator) > 0.0))
        return a; // degenerate: any corner
    return a + ab * (vb / denominator) + ac * (vc / denominator);
}

} // namespace

MeshPicker::MeshPicker(std::vector<glm::dvec3> positions, const std::vector<std::uint32_t>& indices)
    : m_positions(std::move(positions)), m_indices(indices)
{
    const std::uint32_t count = std::uint32_t(m_indices.size() / 3);
    m_triangles.resize(count);
    std::iota(m_triangles.begin(), m_triangles.end(), 0u);
    std::vector<glm::dvec3> centroids(count);
    for (std::uint32_t t = 0; t < count; ++t)
        centroids[t] = (m_positions[m_indices[t * 3]] + m_positions[m_indices[t * 3 + 1]] +
                        m_positions[m_indices[t * 3 + 2]]) /
                       3.0;
    m_nodes.reserve(std::size_t(count) * 2 / kLeafSize + 1);
    if (count > 0)
        build(0, count, centroids);
}

std::uint32_t MeshPicker::build(std::uint32_t first, std::uint32_t count, std::vector<glm::dvec3>& centroids)
{
    const std::uint32_t index = std::uint32_t(m_nodes.size());
    m_nodes.emplace_back();
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    glm::dvec3 centreLo = lo, centreHi = hi;
    for (std::uint32_t i = first; i < first + count; ++i) {
        const std::uint32_t t = m_triangles[i];
        for (int k = 0; k < 3; ++k) {
            lo = glm::min(lo, m_positions[m_indices[t * 3 + std::uint32_t(k)]]);
            hi = glm::max(hi, m_positions[m_indices[t * 3 + std::uint32_t(k)]]);
        }
        centreLo = glm::min(centreLo, centroids[t]);
        centreHi = glm::max(centreHi, centroids[t]);
    }
    m_nodes[index].min = lo;
    m_nodes[index].max = hi;
    const glm::dvec3 extent = centreHi - centreLo;
    if (count <= kLeafSize || !(extent.x > 0.0 || extent.y > 0.0 || extent.z > 0.0)) {
        m_nodes[index].first = first;
        m_nodes[index].count = count;
        return index;
    }
    // The median along the centroids' longest axis: balanced, log2(n) deep.
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    const std::uint32_t half = count / 2;
    std::nth_element(
        m_triangles.begin() + first, m_triangles.begin() + first + half, m_triangles.begin() + first + count,
        [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
    build(first, half, centroids);
    const std::uint32_t right = build(first + half, count - half, centroids);
    m_nodes[index].first = right;
    m_nodes[index].count = 0;
    return index;
}

std::optional<PickHit> MeshPicker::intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                             const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (!(std::abs(det) > 1e-300))
        return std::nullopt; // parallel to the plane, or a degenerate triangle
    const double inv = 1.0 / det;
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) * inv;
    if (u < 0.0 || u > 1.0)
        return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) * inv;
    if (v < 0.0 || u + v > 1.0)
        return std::nullopt;
    const double t = glm::dot(e2, q) * inv;
    if (!(t > 0.0) || !std::isfinite(t))
        return std::nullopt;
    PickHit hit;
    hit.distance = t;
    hit.barycentric = {1.0 - u - v, u, v};
    hit.position = origin + direction * t;
    return hit;
}

// Walks the hierarchy down every box the ray meets within `limit()` (read
// at each node, so a nearest hit can shrink it) and hands each leaf met to
// `leaf(first, count)`, a run of m_triangles.
template <class Limit, class Leaf>
void MeshPicker::visitLeavesMet(const glm::dvec3& origin, const glm::dvec3& direction, Limit&& limit,
                                Leaf&& leaf) const
{
    if (m_nodes.empty())
        return;
    const glm::dvec3 inverse = 1.0 / direction;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = m_nodes[stack[--top]];
        if (!rayMeetsBox(origin, inverse, node.min, node.max, limit()))
            continue;
        if (node.count == 0) {
            stack[top++] = node.first;                                // right
            stack[top++] = std::uint32_t(&node - m_nodes.data()) + 1; // left, first
            continue;
        }
        leaf(node.first, node.count);
    }
}

std::optional<PickHit> MeshPicker::pick(const glm::dvec3& origin, const glm::dvec3& direction,
                                        double maxDistance) const
{
    std::optional<PickHit> best;
    visitLeavesMet(
        origin, direction, [&] { return best ? best->distance : maxDistance; },
        [&](std::uint32_t first, std::uint32_t count) {
            for (std::uint32_t i = first; i < first + count; ++i) {
                const std::uint32_t t = m_triangles[i];
                const std::optional<PickHit> hit =
                    intersect(origin, direction, m_positions[m_indices[t * 3]],
                              m_positions[m_indices[t * 3 + 1]], m_positions[m_indices[t * 3 + 2]]);
                if (hit && hit->distance <= maxDistance && (!best || hit->distance < best->distance)) {
                    best = hit;
                    best->triangle = t;
                }
            }
        });
    return best;
}

void MeshPicker::trianglesMet(const glm::dvec3& origin, const glm::dvec3& direction,
                              std::vector<std::uint32_t>& out) const
{
    visitLeavesMet(
        origin, direction, [] { return std::numeric_limits<double>::infinity(); },
        [&](std::uint32_t first, std::uint32_t count) {
            out.insert(out.end(), m_triangles.begin() + first, m_triangles.begin() + first + count);
        });
}

void MeshPicker::trianglesNear(const glm::dvec3& centre, double radius, std::vector<std::uint32_t>& out) const
{
    if (m_nodes.empty() || !(radius >= 0.0))
        return;
    const double r2 = radius * radius;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t at = stack[--top];
        const Node& node = m_nodes[at];
        if (boxDistanceSquared(centre, node.min, node.max) > r2)
            continue;
        if (node.count == 0) {
            stack[top++] = node.first;
            stack[top++] = at + 1;
            continue;
        }
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            const std::uint32_t t = m_triangles[i];
            const glm::dvec3 q =
                closestOnTriangle(centre, m_positions[m_indices[t * 3]], m_positions[m_indices[t * 3 + 1]],
                                  m_positions[m_indices[t * 3 + 2]]);
            const glm::dvec3 d = q - centre;
            if (glm::dot(d, d) <= r2)
                out.push_back(t);
        }
    }
}

} // namespace fur
