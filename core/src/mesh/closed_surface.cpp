#include <fur/mesh/closed_surface.hpp>
#include <fur/mesh/mesh_edges.hpp>

#include <glm/geometric.hpp>

#include <unordered_map>

namespace fur {

bool closedSurface(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> indices)
{
    const std::vector<std::uint32_t> welded = weldedVertices(positions);
    // Each directed edge (welded ends) and how many triangles run it.
    std::unordered_map<std::uint64_t, int> runs;
    const auto key = [](std::uint32_t from, std::uint32_t to) { return std::uint64_t(from) << 32 | to; };
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t v[3] = {welded[indices[t]], welded[indices[t + 1]], welded[indices[t + 2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
            continue;
        for (int k = 0; k < 3; ++k)
            ++runs[key(v[k], v[(k + 1) % 3])];
    }
    if (runs.empty())
        return false;
    for (const auto& [edge, count] : runs) {
        if (count != 1)
            return false; // two triangles wound alike, or a fin of three or more
        const auto back = runs.find(key(std::uint32_t(edge), std::uint32_t(edge >> 32)));
        if (back == runs.end() || back->second != 1)
            return false; // a border, or a non-manifold edge
    }
    return true;
}

double enclosedVolume(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> indices)
{
    double sixTimes = 0.0;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::dvec3 a(positions[indices[t]]), b(positions[indices[t + 1]]), c(positions[indices[t + 2]]);
        sixTimes += glm::dot(a, glm::cross(b, c));
    }
    return sixTimes / 6.0;
}

bool closedOutwardSurface(const Mesh& mesh)
{
    if (mesh.normals.size() != mesh.positions.size() || !closedSurface(mesh.positions, mesh.indices) ||
        !(enclosedVolume(mesh.positions, mesh.indices) > 0.0))
        return false;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const glm::dvec3 a(mesh.positions[v[0]]), b(mesh.positions[v[1]]), c(mesh.positions[v[2]]);
        const glm::dvec3 face = glm::cross(b - a, c - a);
        if (glm::dot(face, face) == 0.0)
            continue; // no area: no side
        // Within 30 degrees of the face: the clip at n.v < -0.5 (120
        // degrees) then takes only faces turned past 90 degrees, away.
        const double faceLength = glm::length(face);
        for (const std::uint32_t i : v) {
            const glm::dvec3 n(mesh.normals[i]);
            if (!(glm::dot(face, n) >= kMaxNormalLean * faceLength * glm::length(n)))
                return false;
        }
    }
    return true;
}

} // namespace fur
