#include <fur/mesh/closed_surface.hpp>
#include <fur/mesh/mesh_edges.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace fur {

namespace {

// A triangle's welded corners, or false where two of them are one.
bool weldedCorners(const std::vector<std::uint32_t>& welded, std::span<const std::uint32_t> indices,
                   std::size_t t, std::uint32_t (&v)[3])
{
    for (int k = 0; k < 3; ++k)
        v[k] = welded[indices[t + std::size_t(k)]];
    return v[0] != v[1] && v[1] != v[2] && v[2] != v[0];
}

// Six times the signed volume of the tetrahedron (r, a, b, c).
double tetrahedron6(const glm::dvec3& r, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    return glm::dot(glm::dvec3(a) - r, glm::cross(glm::dvec3(b) - r, glm::dvec3(c) - r));
}

// Union-find root with path halving.
std::uint32_t root(std::vector<std::uint32_t>& parent, std::uint32_t v)
{
    while (parent[v] != v)
        v = parent[v] = parent[parent[v]];
    return v;
}

// The triangles closedSurface counts (three welded corners), by their
// offset in the indices, and each pair of them that shares a welded edge
// (on a closed surface every edge is one pair; elsewhere an edge's first
// triangle with each later one); closed as closedSurface defines it: every
// edge run by exactly two of them, in opposite directions.
struct EdgeNeighbours {
    std::vector<std::size_t> triangles;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs; // into `triangles`
    bool closed = false;
};

EdgeNeighbours edgeNeighbours(const std::vector<std::uint32_t>& welded,
                              std::span<const std::uint32_t> indices)
{
    // An undirected welded edge's first triangle, the way that one runs it
    // (from its lower end or not), how many run it, and whether the second
    // ran it the other way.
    struct Edge {
        std::uint32_t first;
        std::uint32_t uses;
        bool upward;
        bool opposed;
    };
    EdgeNeighbours n;
    std::unordered_map<std::uint64_t, Edge> edges;
    edges.reserve(indices.size() / 2); // 3 edges a triangle, each shared by two
    n.triangles.reserve(indices.size() / 3);
    n.pairs.reserve(indices.size() / 2);
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        std::uint32_t v[3];
        if (!weldedCorners(welded, indices, t, v))
            continue;
        const auto slot = std::uint32_t(n.triangles.size());
        n.triangles.push_back(t);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t from = v[k], to = v[(k + 1) % 3];
            const bool upward = from < to;
            const std::uint64_t key = std::uint64_t(std::min(from, to)) << 32 | std::max(from, to);
            const auto [it, first] = edges.try_emplace(key, Edge{slot, 1, upward, false});
            if (first)
                continue;
            Edge& e = it->second;
            if (++e.uses == 2)
                e.opposed = e.upward != upward;
            n.pairs.emplace_back(e.first, slot);
        }
    }
    // A border (one triangle), a fin (three or more), two triangles wound
    // alike (a flipped face), or no triangle at all: open.
    n.closed = !edges.empty() && std::all_of(edges.begin(), edges.end(), [](const auto& e) {
        return e.second.uses == 2 && e.second.opposed;
    });
    return n;
}

glm::dvec3 faceNormal(const Mesh& mesh, std::size_t t)
{
    const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
        c(mesh.positions[mesh.indices[t + 2]]);
    return glm::cross(b - a, c - a);
}

std::vector<double> normalDeviationsWelded(const Mesh& mesh, const std::vector<std::uint32_t>& welded)
{
    if (mesh.normals.size() != mesh.positions.size())
        return std::vector<double>(mesh.positions.size(), std::numbers::pi);
    std::vector<double> deviation(mesh.positions.size(), 0.0);
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t w[3];
        if (!weldedCorners(welded, mesh.indices, t, w))
            continue;
        const std::uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const glm::dvec3 face = faceNormal(mesh, t);
        const double faceLength = glm::length(face);
        if (!(faceLength > 0.0))
            continue; // no area, no side
        for (const std::uint32_t i : v) {
            const glm::dvec3 n(mesh.normals[i]);
            const double nLength = glm::length(n);
            const double cosine =
                nLength > 0.0 ? std::clamp(glm::dot(face, n) / (faceLength * nLength), -1.0, 1.0) : -1.0;
            deviation[i] = std::max(deviation[i], std::acos(cosine));
        }
    }
    return deviation;
}

// The angle between two vectors of nonzero length.
double angleBetween(const glm::dvec3& u, const glm::dvec3& v)
{
    return std::acos(std::clamp(glm::dot(u, v) / (glm::length(u) * glm::length(v)), -1.0, 1.0));
}

// Two normals of one position further apart than this (radians, 0.06
// degrees) make a hard edge; closer, they are a seam's copies.
constexpr double kHardEdge = 1e-3;

// The turns across the shared edges, one pass: the largest angle between
// two triangles' faces (the sharpest crease), and the tightest bend across
// a hard edge (its two triangles give one of its ends different normals, as
// flat shading has everywhere: the strands either side follow their own
// normals), the triangles' mean height above the edge over that angle.
struct EdgeTurns {
    double largestCrease = 0.0;
    double tightestHardBend = std::numeric_limits<double>::infinity();
};

EdgeTurns edgeTurns(const Mesh& mesh, const std::vector<std::uint32_t>& welded, const EdgeNeighbours& n)
{
    const bool normals = mesh.normals.size() == mesh.positions.size();
    EdgeTurns turns;
    for (const auto& [first, second] : n.pairs) {
        const std::size_t s = n.triangles[first], t = n.triangles[second];
        const glm::dvec3 f = faceNormal(mesh, s), g = faceNormal(mesh, t);
        if (!(glm::length(f) > 0.0 && glm::length(g) > 0.0))
            continue; // no area, no side
        const double angle = angleBetween(f, g);
        turns.largestCrease = std::max(turns.largestCrease, angle);
        if (!normals || !(angle > 0.0))
            continue;
        // The shared edge's ends in s (welded to t's), and whether t gives one another normal.
        std::uint32_t ends[2] = {0, 0};
        int shared = 0;
        bool hard = false;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const std::uint32_t vs = mesh.indices[s + std::size_t(i)],
                                    vt = mesh.indices[t + std::size_t(j)];
                if (welded[vs] != welded[vt])
                    continue;
                if (shared < 2)
                    ends[shared++] = vs;
                // Copies a rounding apart (a seam's) are one normal; one vertex, one normal.
                hard = hard ||
                       (vs != vt && mesh.normals[vs] != mesh.normals[vt] &&
                        angleBetween(glm::dvec3(mesh.normals[vs]), glm::dvec3(mesh.normals[vt])) > kHardEdge);
            }
        const double edge =
            glm::length(glm::dvec3(mesh.positions[ends[0]]) - glm::dvec3(mesh.positions[ends[1]]));
        // |f| is twice the triangle's area: its height above the edge is |f| / edge.
        if (hard && shared == 2 && edge > 0.0)
            turns.tightestHardBend =
                std::min(turns.tightestHardBend, 0.5 * (glm::length(f) + glm::length(g)) / edge / angle);
    }
    return turns;
}

// The normals' tightest bend along the counted triangles' edges (how fast
// the strands, which grow along them, fan out): the edge's length over the
// angle between its ends' normals; 0 without normals or with a zero one.
double tightestBendAlongEdges(const Mesh& mesh, const EdgeNeighbours& n)
{
    if (mesh.normals.size() != mesh.positions.size())
        return 0.0;
    double smallest = std::numeric_limits<double>::infinity();
    for (const std::size_t t : n.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.indices[t + std::size_t(k)],
                                b = mesh.indices[t + std::size_t((k + 1) % 3)];
            const glm::dvec3 na(mesh.normals[a]), nb(mesh.normals[b]);
            if (!(glm::length(na) > 0.0 && glm::length(nb) > 0.0))
                return 0.0; // a zero normal: no fur direction to measure
            const double angle = angleBetween(na, nb);
            if (angle > 0.0)
                smallest = std::min(
                    smallest,
                    glm::length(glm::dvec3(mesh.positions[a]) - glm::dvec3(mesh.positions[b])) / angle);
        }
    return smallest;
}

// Whether every connected piece (triangles joined across shared edges; two
// pieces touching at one vertex stay two) encloses a positive volume, each
// taken about a vertex of its own: its first triangle's first corner.
bool everyPiecePositive(const Mesh& mesh, const EdgeNeighbours& n)
{
    std::vector<std::uint32_t> parent(n.triangles.size());
    std::iota(parent.begin(), parent.end(), 0u);
    for (const auto& [first, second] : n.pairs) {
        const std::uint32_t a = root(parent, first), b = root(parent, second);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
    }
    std::unordered_map<std::uint32_t, double> volume; // six times, per piece's root triangle
    for (std::uint32_t slot = 0; slot < n.triangles.size(); ++slot) {
        const std::uint32_t piece = root(parent, slot);
        const std::size_t t = n.triangles[slot];
        volume[piece] += tetrahedron6(glm::dvec3(mesh.positions[mesh.indices[n.triangles[piece]]]),
                                      mesh.positions[mesh.indices[t]], mesh.positions[mesh.indices[t + 1]],
                                      mesh.positions[mesh.indices[t + 2]]);
    }
    return std::all_of(volume.begin(), volume.end(), [](const auto& piece) { return piece.second > 0.0; });
}

} // namespace

bool closedSurface(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> indices)
{
    return edgeNeighbours(weldedVertices(positions), indices).closed;
}

double enclosedVolume(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> indices)
{
    if (indices.empty())
        return 0.0;
    const glm::dvec3 r(positions[indices[0]]);
    double sixTimes = 0.0;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
        sixTimes +=
            tetrahedron6(r, positions[indices[t]], positions[indices[t + 1]], positions[indices[t + 2]]);
    return sixTimes / 6.0;
}

std::vector<double> vertexNormalDeviations(const Mesh& mesh)
{
    return normalDeviationsWelded(mesh, weldedVertices(mesh.positions));
}

double largestNormalDeviation(const Mesh& mesh)
{
    const std::vector<double> d = vertexNormalDeviations(mesh);
    return d.empty() ? 0.0 : *std::max_element(d.begin(), d.end());
}

double largestCreaseAngle(const Mesh& mesh)
{
    const std::vector<std::uint32_t> welded = weldedVertices(mesh.positions);
    return edgeTurns(mesh, welded, edgeNeighbours(welded, mesh.indices)).largestCrease;
}

bool closedOutwardSurface(const Mesh& mesh)
{
    return surfaceShape(mesh).outward;
}

SurfaceShape surfaceShape(const Mesh& mesh)
{
    SurfaceShape shape;
    const std::vector<std::uint32_t> welded = weldedVertices(mesh.positions);
    shape.normalDeviations = normalDeviationsWelded(mesh, welded);
    const EdgeNeighbours n = edgeNeighbours(welded, mesh.indices);
    shape.closed = n.closed;
    const EdgeTurns turns = edgeTurns(mesh, welded, n);
    shape.largestCrease = turns.largestCrease;
    const double along = tightestBendAlongEdges(mesh, n);
    shape.smallestBendRadius = along > 0.0 ? std::min(along, turns.tightestHardBend) : 0.0;
    const bool normalsOut = std::all_of(shape.normalDeviations.begin(), shape.normalDeviations.end(),
                                        [](double d) { return d < std::numbers::pi / 2.0; });
    shape.outward = shape.closed && normalsOut && everyPiecePositive(mesh, n);
    return shape;
}

} // namespace fur
