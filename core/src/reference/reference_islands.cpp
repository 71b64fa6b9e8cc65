#include "reference/reference_islands.hpp"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace fur::reference {

std::vector<double> islandUnitsPerUv(const Mesh& mesh)
{
    const std::size_t triangles = mesh.indices.size() / 3;
    std::vector<std::size_t> part(triangles, 0);
    for (std::size_t p = 0; p < mesh.parts.size(); ++p)
        for (std::size_t t = mesh.parts[p].firstIndex / 3;
             t < (mesh.parts[p].firstIndex + mesh.parts[p].indexCount) / 3; ++t)
            part[t] = p;

    // A corner of the layout: a position and a UV, numbered as first met.
    using Corner = std::array<float, 5>;
    std::map<Corner, std::size_t> cornerIds;
    const auto cornerOf = [&](std::uint32_t v) {
        const Corner c{mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z, mesh.uvs[v].x,
                       mesh.uvs[v].y};
        return cornerIds.try_emplace(c, cornerIds.size()).first->second;
    };
    // Who touches whom: triangles by shared edge (two corners, one part) and by shared vertex.
    std::map<std::pair<std::pair<std::size_t, std::size_t>, std::size_t>, std::vector<std::size_t>>
        edgeOfPart;
    std::vector<std::vector<std::size_t>> byVertex(mesh.vertexCount());
    for (std::size_t t = 0; t < triangles; ++t) {
        std::size_t ids[3];
        for (int c = 0; c < 3; ++c) {
            ids[c] = cornerOf(mesh.indices[t * 3 + std::size_t(c)]);
            byVertex[mesh.indices[t * 3 + std::size_t(c)]].push_back(t);
        }
        for (int c = 0; c < 3; ++c) {
            const std::size_t a = ids[c], b = ids[(c + 1) % 3];
            if (a != b)
                edgeOfPart[{{std::min(a, b), std::max(a, b)}, part[t]}].push_back(t);
        }
    }
    std::vector<std::vector<std::size_t>> neighbours(triangles);
    for (const auto& [edge, list] : edgeOfPart)
        for (const std::size_t t : list)
            neighbours[t].insert(neighbours[t].end(), list.begin(), list.end());
    for (const auto& list : byVertex)
        for (const std::size_t t : list)
            neighbours[t].insert(neighbours[t].end(), list.begin(), list.end());

    // Flood each island, summing its areas, then give its vertices the ratio.
    std::vector<double> out(mesh.vertexCount(), 0.0);
    std::vector<bool> seen(triangles, false);
    for (std::size_t start = 0; start < triangles; ++start) {
        if (seen[start])
            continue;
        std::vector<std::size_t> island{start}, stack{start};
        seen[start] = true;
        while (!stack.empty()) {
            const std::size_t t = stack.back();
            stack.pop_back();
            for (const std::size_t n : neighbours[t])
                if (!seen[n]) {
                    seen[n] = true;
                    island.push_back(n);
                    stack.push_back(n);
                }
        }
        double surface = 0.0, uv = 0.0;
        for (const std::size_t t : island) {
            const std::uint32_t* v = &mesh.indices[t * 3];
            const glm::dvec3 a(mesh.positions[v[0]]), b(mesh.positions[v[1]]), c(mesh.positions[v[2]]);
            const glm::dvec2 ua(mesh.uvs[v[0]]), ub(mesh.uvs[v[1]]), uc(mesh.uvs[v[2]]);
            surface += glm::length(glm::cross(b - a, c - a)) / 2.0;
            const glm::dvec2 e1 = ub - ua, e2 = uc - ua;
            uv += std::abs(e1.x * e2.y - e1.y * e2.x) / 2.0;
        }
        const double ratio = uv > 1e-12 ? std::sqrt(surface / uv) : 0.0;
        for (const std::size_t t : island)
            for (int c = 0; c < 3; ++c)
                out[mesh.indices[t * 3 + std::size_t(c)]] = ratio;
    }
    return out;
}

} // namespace fur::reference
