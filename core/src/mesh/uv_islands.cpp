#include <fur/mesh/mesh_edges.hpp>
#include <fur/mesh/uv_islands.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace fur {

namespace {

// Below this a UV area is none: a thousandth of a texel of a 1024 atlas
// on a side, where the factor would be the rounding of the UVs.
constexpr double kMinUvArea = 1e-12;

// Disjoint sets of triangles, by path halving and union by index.
struct TriangleSets {
    std::vector<std::uint32_t> parent;
    explicit TriangleSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t t)
    {
        while (parent[t] != t)
            t = parent[t] = parent[parent[t]];
        return t;
    }
    void join(std::uint32_t a, std::uint32_t b)
    {
        a = find(a), b = find(b);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
    }
};

// An edge of the UV layout: its welded ends in order, their UVs' bits and the part.
struct EdgeKey {
    std::uint32_t low = 0, high = 0;
    std::uint32_t uv[4] = {};
    std::uint32_t part = 0;
    bool operator==(const EdgeKey& o) const
    {
        return low == o.low && high == o.high && part == o.part && std::equal(uv, uv + 4, o.uv);
    }
};

struct EdgeKeyHash {
    std::size_t operator()(const EdgeKey& k) const
    {
        std::uint64_t h = 1469598103934665603ull;
        const auto mix = [&h](std::uint32_t v) { h = (h ^ v) * 1099511628211ull; };
        mix(k.low), mix(k.high), mix(k.part);
        for (const std::uint32_t v : k.uv)
            mix(v);
        return std::size_t(h);
    }
};

std::uint32_t bitsOf(float f)
{
    return std::bit_cast<std::uint32_t>(f == 0.0f ? 0.0f : f); // -0 and +0 alike
}

} // namespace

double UvIsland::unitsPerUv() const
{
    return uvArea > kMinUvArea ? std::sqrt(surfaceArea / uvArea) : 0.0;
}

std::vector<float> UvIslands::vertexUnitsPerUv() const
{
    std::vector<float> out(vertexIsland.size(), 0.0f);
    for (std::size_t v = 0; v < out.size(); ++v)
        if (vertexIsland[v] != kNoIsland)
            out[v] = float(islands[vertexIsland[v]].unitsPerUv());
    return out;
}

UvIslands findUvIslands(const Mesh& mesh)
{
    return findUvIslands(mesh.positions, mesh.uvs, mesh.indices, mesh.parts);
}

UvIslands findUvIslands(const std::vector<glm::vec3>& positions, const std::vector<glm::vec2>& uvs,
                        const std::vector<std::uint32_t>& indices, const std::vector<MeshPart>& parts)
{
    const std::size_t triangles = indices.size() / 3;
    std::vector<std::uint32_t> partOf(triangles, 0);
    for (std::size_t p = 0; p < parts.size(); ++p)
        std::fill_n(partOf.begin() + parts[p].firstIndex / 3, parts[p].indexCount / 3, std::uint32_t(p));

    TriangleSets sets(triangles);
    const std::vector<std::uint32_t> welded = weldedVertices(positions);
    constexpr std::uint32_t kNone = ~0u;
    std::vector<std::uint32_t> firstTriangleOf(positions.size(), kNone);
    std::unordered_map<EdgeKey, std::uint32_t, EdgeKeyHash> firstTriangleOfEdge;
    firstTriangleOfEdge.reserve(triangles * 3);
    for (std::uint32_t t = 0; t < triangles; ++t) {
        const std::uint32_t* corner = &indices[std::size_t(t) * 3];
        for (int c = 0; c < 3; ++c) {
            std::uint32_t& first = firstTriangleOf[corner[c]];
            if (first == kNone)
                first = t;
            else
                sets.join(first, t);
            std::uint32_t a = corner[c], b = corner[(c + 1) % 3];
            if (welded[a] == welded[b])
                continue; // no edge: both ends at one place
            if (welded[a] > welded[b])
                std::swap(a, b);
            const glm::vec2 ua = uvs[a], ub = uvs[b];
            const EdgeKey key{
                welded[a], welded[b], {bitsOf(ua.x), bitsOf(ua.y), bitsOf(ub.x), bitsOf(ub.y)}, partOf[t]};
            const auto [it, inserted] = firstTriangleOfEdge.try_emplace(key, t);
            if (!inserted)
                sets.join(it->second, t);
        }
    }

    UvIslands out;
    std::vector<std::uint32_t> islandOfRoot(triangles, kNone);
    out.vertexIsland.assign(positions.size(), UvIslands::kNoIsland);
    for (std::uint32_t t = 0; t < triangles; ++t) {
        std::uint32_t& island = islandOfRoot[sets.find(t)];
        if (island == kNone) {
            island = std::uint32_t(out.islands.size());
            out.islands.push_back({.part = partOf[t]});
        }
        const std::uint32_t* corner = &indices[std::size_t(t) * 3];
        const glm::dvec3 p0(positions[corner[0]]), p1(positions[corner[1]]), p2(positions[corner[2]]);
        const glm::dvec2 u0(uvs[corner[0]]), u1(uvs[corner[1]]), u2(uvs[corner[2]]);
        const glm::dvec2 du = u1 - u0, dv = u2 - u0;
        UvIsland& is = out.islands[island];
        ++is.triangles;
        is.surfaceArea += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
        is.uvArea += 0.5 * std::abs(du.x * dv.y - du.y * dv.x);
        for (int c = 0; c < 3; ++c)
            out.vertexIsland[corner[c]] = island;
    }
    return out;
}

} // namespace fur
