// Tangent frames by the MikkTSpace algorithm (Morten Mikkelsen, "Simulation
// of Wrinkled Surfaces Revisited", 2008), which glTF 2.0 names for a
// primitive without TANGENT, written here from its description:
// 1. Corners are one vertex when position, normal and UV are equal (within
//    a part), whatever their index.
// 2. Each triangle has a direction of increasing u (dp/du) and an
//    orientation: the sign of its area in UV space.
// 3. At each vertex, the triangles of one orientation that reach each other
//    across edges at it form a group; a vertex gets one frame per group
//    (a mirror seam's vertex two, so it is split).
// 4. A group's tangent is the sum over its corners of the triangle's dp/du
//    projected into the plane of the vertex normal and made unit, weighted
//    by the corner's angle in that plane; its handedness is the
//    orientation (+1 where u, v and the normal are right-handed).
// Triangles without UV area take the frame of a group at their vertex, or
// any direction in the tangent plane with handedness +1.

#include "mesh/vertex_copy.hpp"

#include <fur/mesh/mesh.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace fur {

namespace {

struct TriangleFrame {
    glm::dvec3 alongU{0.0}; // dp/du, not unit
    bool orientationPreserving = true;
    bool usable = false; // it has UV area and a finite dp/du
};

TriangleFrame triangleFrame(const glm::dvec3 p[3], const glm::dvec2 uv[3])
{
    TriangleFrame f;
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
    const double area = d1.x * d2.y - d2.x * d1.y; // twice the signed UV area
    if (!(std::abs(area) > 1e-20) || !std::isfinite(area))
        return f;
    f.alongU = (e1 * d2.y - e2 * d1.y) / area;
    f.orientationPreserving = area > 0.0;
    f.usable = std::isfinite(glm::dot(f.alongU, f.alongU)) && glm::dot(f.alongU, f.alongU) > 0.0;
    return f;
}

glm::dvec3 inPlane(const glm::dvec3& v, const glm::dvec3& n)
{
    return v - n * glm::dot(n, v);
}

glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& fallback)
{
    const double l = glm::length(v);
    return l > 1e-300 && std::isfinite(l) ? v / l : fallback;
}

// Any unit direction in the plane of `n`: the axis least along it, made orthogonal.
glm::dvec3 anyTangent(const glm::dvec3& n)
{
    const glm::dvec3 a = glm::abs(n);
    const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                            : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
    return unitOr(inPlane(axis, n), {1.0, 0.0, 0.0});
}

// A hash of 32-bit words (FNV-1a), for the maps below.
template <std::size_t N> struct WordsHash {
    std::size_t operator()(const std::array<std::uint32_t, N>& words) const
    {
        std::uint64_t h = 14695981039346656037ull;
        for (std::uint32_t w : words)
            for (int byte = 0; byte < 4; ++byte) {
                h ^= (w >> (8 * byte)) & 0xffu;
                h *= 1099511628211ull;
            }
        return std::size_t(h);
    }
};

// Corners welded by value: position, normal and UV bit for bit, and part;
// each corner's welded vertex as a dense id.
std::vector<std::uint32_t> weldedCorners(const Mesh& mesh, const std::vector<std::uint32_t>& partOf,
                                         std::size_t corners)
{
    const auto bits = [](float f) {
        std::uint32_t u;
        std::memcpy(&u, &f, sizeof u);
        return f == 0.0f ? 0u : u; // -0 and +0 alike
    };
    // Vertices first (one key each, not one per corner).
    using VertexKey = std::array<std::uint32_t, 8>;
    std::unordered_map<VertexKey, std::uint32_t, WordsHash<8>> firstVertex;
    firstVertex.reserve(mesh.positions.size());
    std::vector<std::uint32_t> vertexId(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec3& p = mesh.positions[v];
        const glm::vec3& n = mesh.normals[v];
        const glm::vec2& uv = mesh.uvs[v];
        const VertexKey key{bits(p.x), bits(p.y), bits(p.z),  bits(n.x),
                            bits(n.y), bits(n.z), bits(uv.x), bits(uv.y)};
        vertexId[v] = firstVertex.try_emplace(key, std::uint32_t(firstVertex.size())).first->second;
    }
    // Then the part: one vertex used by two parts is two.
    std::vector<std::uint32_t> welded(corners);
    const bool oneOrNoPart =
        std::all_of(partOf.begin(), partOf.end(), [](std::uint32_t p) { return p == 0; });
    if (oneOrNoPart) {
        for (std::size_t c = 0; c < corners; ++c)
            welded[c] = vertexId[mesh.indices[c]];
        return welded;
    }
    std::unordered_map<std::uint64_t, std::uint32_t> firstCorner;
    firstCorner.reserve(firstVertex.size());
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint64_t key = std::uint64_t(vertexId[mesh.indices[c]]) << 32 | partOf[c / 3];
        welded[c] = firstCorner.try_emplace(key, std::uint32_t(firstCorner.size())).first->second;
    }
    return welded;
}

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

struct CornerFrames {
    std::vector<glm::vec4> frame;     // per corner (index into Mesh::indices)
    std::vector<std::uint32_t> group; // per corner: its group's representative corner
};

CornerFrames cornerFrames(const Mesh& mesh)
{
    const std::size_t corners = mesh.indices.size() - mesh.indices.size() % 3;
    std::vector<std::uint32_t> partOf(corners / 3, 0);
    for (std::size_t k = 0; k < mesh.parts.size(); ++k)
        for (std::uint32_t i = mesh.parts[k].firstIndex;
             i < mesh.parts[k].firstIndex + mesh.parts[k].indexCount && i / 3 < partOf.size(); i += 3)
            partOf[i / 3] = std::uint32_t(k);
    const std::vector<std::uint32_t> vertexOf = weldedCorners(mesh, partOf, corners);

    std::vector<TriangleFrame> triangles(corners / 3);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        glm::dvec3 p[3];
        glm::dvec2 uv[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = glm::dvec3(mesh.positions[mesh.indices[3 * t + std::size_t(k)]]);
            uv[k] = glm::dvec2(mesh.uvs[mesh.indices[3 * t + std::size_t(k)]]);
        }
        triangles[t] = triangleFrame(p, uv);
    }

    // Groups: corners at one welded vertex, of usable triangles of one
    // orientation, joined when their triangles share an edge at it.
    std::vector<std::uint32_t> parent(corners);
    std::iota(parent.begin(), parent.end(), 0u);
    // Each corner's two edges as (vertex, other end, orientation), sorted:
    // corners with the same one are neighbours in the list.
    const std::uint64_t ids =
        vertexOf.empty() ? 1 : *std::max_element(vertexOf.begin(), vertexOf.end()) + 1ull;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;
    edges.reserve(2 * corners);
    for (std::size_t c = 0; c < corners; ++c) {
        const std::size_t t = c / 3;
        if (!triangles[t].usable)
            continue;
        const std::size_t base = 3 * t;
        for (std::size_t other : {base + (c - base + 1) % 3, base + (c - base + 2) % 3})
            edges.emplace_back((std::uint64_t(vertexOf[c]) * ids + vertexOf[other]) * 2 +
                                   std::uint64_t(triangles[t].orientationPreserving),
                               std::uint32_t(c));
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 1; i < edges.size(); ++i)
        if (edges[i].first == edges[i - 1].first)
            parent[findRoot(parent, edges[i].second)] = findRoot(parent, edges[i - 1].second);

    // Each group's sum of its corners' projected, unit dp/du, weighted by
    // the corner's angle in the normal's plane.
    std::vector<glm::dvec3> sum(corners, glm::dvec3(0.0));
    for (std::size_t c = 0; c < corners; ++c) {
        const std::size_t t = c / 3, base = 3 * t;
        if (!triangles[t].usable)
            continue;
        const glm::dvec3 n(mesh.normals[mesh.indices[c]]);
        const glm::dvec3 at(mesh.positions[mesh.indices[c]]);
        const glm::dvec3 a(mesh.positions[mesh.indices[base + (c - base + 1) % 3]]);
        const glm::dvec3 b(mesh.positions[mesh.indices[base + (c - base + 2) % 3]]);
        const glm::dvec3 ea = unitOr(inPlane(a - at, n), glm::dvec3(0.0));
        const glm::dvec3 eb = unitOr(inPlane(b - at, n), glm::dvec3(0.0));
        const double angle = std::acos(std::clamp(glm::dot(ea, eb), -1.0, 1.0));
        sum[findRoot(parent, std::uint32_t(c))] +=
            unitOr(inPlane(triangles[t].alongU, n), glm::dvec3(0.0)) * angle;
    }

    CornerFrames out;
    out.frame.resize(corners);
    out.group.resize(corners);
    constexpr std::uint32_t kNone = std::uint32_t(-1);
    std::vector<std::uint32_t> groupAtVertex(std::size_t(ids), kNone); // a welded vertex's first usable group
    for (std::size_t c = 0; c < corners; ++c) {
        const glm::dvec3 n(mesh.normals[mesh.indices[c]]);
        if (!triangles[c / 3].usable)
            continue;
        const std::uint32_t root = findRoot(parent, std::uint32_t(c));
        out.group[c] = root;
        const glm::dvec3 t = unitOr(sum[root], anyTangent(n));
        out.frame[c] = glm::vec4(glm::vec3(t), triangles[c / 3].orientationPreserving ? 1.0f : -1.0f);
        if (groupAtVertex[vertexOf[c]] == kNone)
            groupAtVertex[vertexOf[c]] = root;
    }
    for (std::size_t c = 0; c < corners; ++c) {
        if (triangles[c / 3].usable)
            continue;
        if (const std::uint32_t found = groupAtVertex[vertexOf[c]]; found != kNone) {
            out.group[c] = found;
            out.frame[c] = out.frame[found];
        } else {
            out.group[c] = std::uint32_t(corners) + vertexOf[c]; // a group of its own per welded vertex
            out.frame[c] = glm::vec4(glm::vec3(anyTangent(glm::dvec3(mesh.normals[mesh.indices[c]]))), 1.0f);
        }
    }
    return out;
}

} // namespace

void generateTangents(Mesh& mesh, const std::vector<char>* known)
{
    const CornerFrames corners = cornerFrames(mesh);
    const std::size_t stored = mesh.positions.size();
    mesh.tangents.resize(stored, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    const auto isKnown = [&](std::uint32_t v) { return known && v < known->size() && (*known)[v]; };
    // The first group met at a vertex takes the vertex; another group there
    // takes a copy of it (a split), one copy per group.
    std::vector<std::uint32_t> firstGroup(stored, std::uint32_t(-1));
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> copies; // (vertex, group) -> vertex
    for (std::size_t c = 0; c < corners.frame.size(); ++c) {
        const std::uint32_t v = mesh.indices[c];
        if (isKnown(v))
            continue;
        const std::uint32_t group = corners.group[c];
        if (firstGroup[v] == std::uint32_t(-1)) {
            firstGroup[v] = group;
            mesh.tangents[v] = corners.frame[c];
        } else if (firstGroup[v] != group) {
            const auto [at, added] = copies.try_emplace({v, group}, 0u);
            if (added) {
                at->second = appendVertexCopy(mesh, v);
                mesh.tangents[at->second] = corners.frame[c];
            }
            mesh.indices[c] = at->second;
        }
    }
    // Vertices no triangle uses: any frame in their plane.
    for (std::size_t v = 0; v < stored; ++v)
        if (firstGroup[v] == std::uint32_t(-1) && !isKnown(std::uint32_t(v)))
            mesh.tangents[v] = glm::vec4(glm::vec3(anyTangent(glm::dvec3(mesh.normals[v]))), 1.0f);
}

std::vector<glm::vec4> tangentFrames(const Mesh& mesh)
{
    if (!mesh.tangents.empty())
        return mesh.tangents;
    // A mesh that cannot be split here (the built-in shapes, whose seams
    // split their vertices already): each vertex takes its first group's frame.
    const CornerFrames corners = cornerFrames(mesh);
    std::vector<glm::vec4> frames(mesh.positions.size(), glm::vec4(0.0f));
    std::vector<char> set(mesh.positions.size(), 0);
    for (std::size_t c = 0; c < corners.frame.size(); ++c) {
        const std::uint32_t v = mesh.indices[c];
        if (!set[v]) {
            frames[v] = corners.frame[c];
            set[v] = 1;
        }
    }
    for (std::size_t v = 0; v < frames.size(); ++v)
        if (!set[v])
            frames[v] = glm::vec4(glm::vec3(anyTangent(glm::dvec3(mesh.normals[v]))), 1.0f);
    return frames;
}

} // namespace fur
