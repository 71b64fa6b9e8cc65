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
    // The vertices welded to none so far, in boxes of side 2 eps: those
    // within eps of a point lie in its box or the next ones.
    const double side = eps > 0.0 ? 2.0 * eps : 1.0;
    std::map<std::array<long long, 3>, std::vector<std::uint32_t>> boxes;
    for (std::uint32_t v = 0; v < positions.size(); ++v) {
        const glm::dvec3 p(positions[v]);
        const std::array<long long, 3> box = {(long long)std::floor(p.x / side),
                                              (long long)std::floor(p.y / side),
                                              (long long)std::floor(p.z / side)};
        std::uint32_t found = v;
        for (long long i = -1; i <= 1; ++i)
            for (long long j = -1; j <= 1; ++j)
                for (long long k = -1; k <= 1; ++k) {
                    const auto near = boxes.find({box[0] + i, box[1] + j, box[2] + k});
                    if (near == boxes.end())
                        continue;
                    for (const std::uint32_t r : near->second) {
                        const glm::dvec3 q(positions[r]);
                        if (std::abs(q.x - p.x) <= eps && std::abs(q.y - p.y) <= eps &&
                            std::abs(q.z - p.z) <= eps && (found == v || r < found))
                            found = r;
                    }
                }
        if (found == v)
            boxes[box].push_back(v);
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
