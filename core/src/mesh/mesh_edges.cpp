#include <fur/mesh/mesh_edges.hpp>

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace fur {

namespace {

using Cell = std::array<std::int64_t, 3>;

struct CellHash {
    std::size_t operator()(const Cell& c) const
    {
        std::uint64_t h = 1469598103934665603ull;
        for (const std::int64_t v : c)
            h = (h ^ std::uint64_t(v)) * 1099511628211ull;
        return std::size_t(h);
    }
};

} // namespace

double weldTolerance(const std::vector<glm::vec3>& positions)
{
    glm::dvec3 lo(0.0), hi(0.0);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const glm::dvec3 p(positions[i]);
        lo = i == 0 ? p : glm::min(lo, p);
        hi = i == 0 ? p : glm::max(hi, p);
    }
    const glm::dvec3 size = hi - lo;
    return kWeldTolerance * std::max({size.x, size.y, size.z});
}

std::vector<std::uint32_t> weldedVertices(const std::vector<glm::vec3>& positions)
{
    const double eps = weldTolerance(positions);
    // Representatives by grid cell of side eps: one within eps of a point
    // lies in the point's cell or a neighbour. Two points in one cell are
    // within eps on every axis but where the division rounds, so a cell
    // holds one representative but for such a case: each cell keeps its
    // first, and each representative the next in its cell (one map entry
    // and no list allocated per cell).
    constexpr std::uint32_t kNone = ~0u;
    std::unordered_map<Cell, std::uint32_t, CellHash> firstInCell;
    firstInCell.reserve(positions.size());
    std::vector<std::uint32_t> nextInCell(positions.size(), kNone);
    const auto cellOf = [eps](const glm::dvec3& p) {
        return eps > 0.0 ? Cell{std::int64_t(std::floor(p.x / eps)), std::int64_t(std::floor(p.y / eps)),
                                std::int64_t(std::floor(p.z / eps))}
                         : Cell{0, 0, 0};
    };
    std::vector<std::uint32_t> welded(positions.size());
    for (std::uint32_t v = 0; v < positions.size(); ++v) {
        const glm::dvec3 p(positions[v]);
        const Cell c = cellOf(p);
        std::uint32_t found = v;
        for (std::int64_t dz = -1; dz <= 1 && found == v; ++dz)
            for (std::int64_t dy = -1; dy <= 1 && found == v; ++dy)
                for (std::int64_t dx = -1; dx <= 1 && found == v; ++dx) {
                    const auto near = firstInCell.find({c[0] + dx, c[1] + dy, c[2] + dz});
                    if (near == firstInCell.end())
                        continue;
                    for (std::uint32_t r = near->second; r != kNone; r = nextInCell[r]) {
                        const glm::dvec3 d = glm::abs(glm::dvec3(positions[r]) - p);
                        // The first representative (by index) within eps.
                        if (d.x <= eps && d.y <= eps && d.z <= eps && (found == v || r < found))
                            found = r;
                    }
                }
        if (found == v) {
            // Put at the head: a cell's list runs newest first, which the
            // lowest index taken above does not mind.
            const auto [head, first] = firstInCell.try_emplace(c, v);
            if (!first) {
                nextInCell[v] = head->second;
                head->second = v;
            }
        }
        welded[v] = found;
    }
    return welded;
}

std::vector<MeshEdge> meshEdges(const std::vector<glm::vec3>& positions,
                                std::span<const std::uint32_t> indices)
{
    const std::vector<std::uint32_t> welded = weldedVertices(positions);
    std::unordered_set<std::uint64_t> seen;
    std::vector<MeshEdge> edges;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = indices[t + std::size_t(k)], b = indices[t + std::size_t((k + 1) % 3)];
            const std::uint32_t wa = welded[a], wb = welded[b];
            if (wa == wb)
                continue;
            const std::uint64_t key =
                wa < wb ? (std::uint64_t(wa) << 32 | wb) : (std::uint64_t(wb) << 32 | wa);
            if (seen.insert(key).second)
                edges.push_back({a, b, std::uint32_t(t / 3)});
        }
    return edges;
}

} // namespace fur
