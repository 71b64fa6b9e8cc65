#include "reference/reference_fins.hpp"

#include "reference/reference_strands.hpp"

#include <fur/mesh/mesh_edges.hpp>

#include <algorithm>
#include <cmath>

namespace fur::reference {

EdgeSet::EdgeSet(const std::vector<glm::vec3>& positions) : m_welded(positions.size())
{
    double largest = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
        double lo = 0.0, hi = 0.0;
        for (std::size_t i = 0; i < positions.size(); ++i) {
            lo = i == 0 ? positions[i][axis] : std::min(lo, double(positions[i][axis]));
            hi = i == 0 ? positions[i][axis] : std::max(hi, double(positions[i][axis]));
        }
        largest = std::max(largest, hi - lo);
    }
    const double eps = kWeldTolerance * largest;
    // The vertices welded to none so far, by x: the candidates lie within
    // eps of a vertex's x.
    std::multimap<double, std::uint32_t> byX;
    for (std::uint32_t v = 0; v < positions.size(); ++v) {
        const glm::dvec3 p(positions[v]);
        std::uint32_t found = v;
        for (auto it = byX.lower_bound(p.x - eps); it != byX.end() && it->first <= p.x + eps; ++it) {
            const glm::dvec3 q(positions[it->second]);
            if (std::abs(q.y - p.y) <= eps && std::abs(q.z - p.z) <= eps && std::abs(q.x - p.x) <= eps &&
                (found == v || it->second < found))
                found = it->second;
        }
        if (found == v)
            byX.emplace(p.x, v);
        m_welded[v] = found;
    }
}

void EdgeSet::add(const std::vector<std::uint32_t>& triangles, std::vector<std::array<std::uint32_t, 2>>& out)
{
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t a = triangles[t + k], b = triangles[t + (k + 1) % 3];
            const std::uint32_t wa = m_welded[a], wb = m_welded[b];
            if (wa == wb)
                continue;
            if (m_seen.insert({std::min(wa, wb), std::max(wa, wb)}).second)
                out.push_back({a, b});
        }
}

double finSideView(const StrandSettings* shape, const Texture& mask, const glm::dvec2& uv,
                   const glm::dvec2& uvDx, const glm::dvec2& uvDy, double h)
{
    const glm::dvec2 size = glm::dvec2(mask.width(), mask.height()) * (shape ? shape->density : 1.0);
    const glm::dvec2 dx = uvDx * size, dy = uvDy * size;
    const glm::dvec2 along = dx.x * dx.x + dx.y * dx.y >= dy.x * dy.x + dy.y * dy.y ? dx : dy;
    const double l = std::sqrt(along.x * along.x + along.y * along.y);
    const glm::dvec2 across =
        l > 0.0 ? glm::dvec2(-along.y, along.x) / (l * size) : glm::dvec2(1.0, 0.0) / size;
    const double footprint = shape ? strandFootprint(*shape, mask, uvDx, uvDy) : 0.0;
    double clear = 1.0;
    for (int k = 0; k < kFinDepth; ++k) {
        const glm::dvec2 at = uv + across * (k - 0.5 * (kFinDepth - 1));
        const double c = shape ? shapedStrand(*shape, mask, at, h, footprint) : mask.sample(at).r;
        clear *= 1.0 - std::clamp(c, 0.0, 1.0);
    }
    return 1.0 - clear;
}

} // namespace fur::reference
