#include "mesh/vertex_copy.hpp"
#include <fur/base/error.hpp>

#include <fur/mesh/mesh.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace fur {

Bounds Mesh::bounds() const
{
    Bounds b;
    for (const glm::vec3& p : positions)
        b.extend(glm::dvec3(p));
    return b;
}

namespace {

// Corners that share a position get one normal, so a UV seam (vertices split
// only for their UVs) shades smoothly. Positions are compared exactly: the
// seam duplicates are bit-identical copies.
std::vector<std::uint32_t> positionGroups(const Mesh& mesh)
{
    struct Less {
        bool operator()(const glm::vec3& a, const glm::vec3& b) const
        {
            if (a.x != b.x)
                return a.x < b.x;
            if (a.y != b.y)
                return a.y < b.y;
            return a.z < b.z;
        }
    };
    std::map<glm::vec3, std::uint32_t, Less> first;
    std::vector<std::uint32_t> group(mesh.positions.size());
    for (std::uint32_t i = 0; i < mesh.positions.size(); ++i)
        group[i] = first.try_emplace(mesh.positions[i], i).first->second;
    return group;
}

double cornerAngle(const glm::dvec3& at, const glm::dvec3& a, const glm::dvec3& b)
{
    const glm::dvec3 u = a - at;
    const glm::dvec3 v = b - at;
    const double lu = glm::length(u);
    const double lv = glm::length(v);
    if (lu <= 0.0 || lv <= 0.0)
        return 0.0;
    return std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0, 1.0));
}

} // namespace

void generateNormals(Mesh& mesh, NormalWeighting weighting)
{
    const std::vector<std::uint32_t> group = positionGroups(mesh);
    std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const glm::dvec3 p[3] = {mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]};
        const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
        const double twiceArea = glm::length(cross);
        if (!(twiceArea > 0.0) || !std::isfinite(twiceArea))
            continue; // degenerate: no direction to contribute
        const glm::dvec3 faceNormal = cross / twiceArea;
        for (int c = 0; c < 3; ++c) {
            const double w = weighting == NormalWeighting::Area
                                 ? twiceArea
                                 : cornerAngle(p[c], p[(c + 1) % 3], p[(c + 2) % 3]);
            sum[group[idx[c]]] += faceNormal * w;
        }
    }
    mesh.normals.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3 n = sum[group[i]];
        const double len = glm::length(n);
        mesh.normals[i] = len > 1e-300 ? glm::vec3(n / len) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

std::uint32_t appendVertexCopy(Mesh& mesh, std::uint32_t v)
{
    const auto n = std::uint32_t(mesh.positions.size());
    mesh.positions.push_back(mesh.positions[v]);
    mesh.normals.push_back(mesh.normals[v]);
    mesh.uvs.push_back(mesh.uvs[v]);
    if (!mesh.tangents.empty())
        mesh.tangents.push_back(mesh.tangents[v]);
    if (!mesh.lengthFactors.empty())
        mesh.lengthFactors.push_back(mesh.lengthFactors[v]);
    MeshDeformation& d = mesh.deformation;
    if (!d.influences.empty())
        d.influences.push_back(d.influences[v]);
    if (!d.morphs.empty())
        d.morphs.push_back(d.morphs[v]); // the same deltas
    return n;
}

void generateBoxUvs(Mesh& mesh, const std::vector<char>* known)
{
    const Bounds b = mesh.bounds();
    const glm::dvec3 size = b.empty() ? glm::dvec3(1.0) : glm::max(b.size(), glm::dvec3(1e-30));
    // One scale for every axis: the texture's size on the surface does not
    // depend on which axis a face chose.
    const double scale = std::max({size.x, size.y, size.z});
    const std::size_t stored = mesh.positions.size();
    mesh.uvs.resize(stored);
    const auto project = [&](std::size_t v, int axis) {
        const glm::dvec3 p = (glm::dvec3(mesh.positions[v]) - b.min) / scale;
        return axis == 0 ? glm::vec2(p.y, p.z) : axis == 1 ? glm::vec2(p.x, p.z) : glm::vec2(p.x, p.y);
    };
    // The vertex standing for (stored vertex, axis); a vertex that two axes
    // need is split, every attribute copied (a seam, never a smear).
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::array<std::uint32_t, 3>> copies(stored, {kNone, kNone, kNone});
    std::vector<char> used(stored, 0);
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t c[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        if (known && (*known)[c[0]] && (*known)[c[1]] && (*known)[c[2]])
            continue;
        const glm::dvec3 p0(mesh.positions[c[0]]), p1(mesh.positions[c[1]]), p2(mesh.positions[c[2]]);
        glm::dvec3 n = glm::abs(glm::cross(p1 - p0, p2 - p0));
        if (!(n.x + n.y + n.z > 0.0)) // degenerate: the corners' normals decide
            n = glm::abs(glm::dvec3(mesh.normals[c[0]]) + glm::dvec3(mesh.normals[c[1]]) +
                         glm::dvec3(mesh.normals[c[2]]));
        const int axis = n.x >= n.y && n.x >= n.z ? 0 : n.y >= n.z ? 1 : 2;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = c[k];
            std::uint32_t& copy = copies[v][std::size_t(axis)];
            if (copy == kNone) {
                copy = used[v] ? appendVertexCopy(mesh, v) : v;
                used[v] = 1;
                mesh.uvs[copy] = project(v, axis);
            }
            mesh.indices[t + std::size_t(k)] = copy;
        }
    }
}

namespace {

bool finite(const glm::vec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <class Fail> void validateDeformation(const MeshDeformation& d, std::size_t n, const Fail& fail)
{
    if (!d.influences.empty() && d.influences.size() != n)
        fail(std::to_string(d.influences.size()) + " skin influences for " + std::to_string(n) +
             " positions");
    for (std::size_t i = 0; i < d.influences.size(); ++i)
        for (int k = 0; k < kMaxInfluences; ++k) {
            const float w = d.influences[i].weights[std::size_t(k)];
            if (!(w >= 0.0f && std::isfinite(w)))
                fail("skin weight " + std::to_string(k) + " of vertex " + std::to_string(i) +
                     " is not a finite value >= 0");
            if (w > 0.0f && d.influences[i].joints[std::size_t(k)] >= d.paletteSize)
                fail("vertex " + std::to_string(i) + " is skinned to palette entry " +
                     std::to_string(d.influences[i].joints[std::size_t(k)]) + " of " +
                     std::to_string(d.paletteSize));
        }
    if (!d.morphs.empty() && d.morphs.size() != n)
        fail(std::to_string(d.morphs.size()) + " morph ranges for " + std::to_string(n) + " positions");
    if (d.positionDeltas.size() != d.normalDeltas.size())
        fail(std::to_string(d.positionDeltas.size()) + " morph position deltas but " +
             std::to_string(d.normalDeltas.size()) + " normal deltas");
    for (std::size_t i = 0; i < d.morphs.size(); ++i) {
        const MorphRange& r = d.morphs[i];
        if (std::size_t(r.firstDelta) + r.count > d.positionDeltas.size() ||
            std::size_t(r.firstWeight) + r.count > d.morphWeightCount)
            fail("the morph range of vertex " + std::to_string(i) + " is beyond the deltas or weights");
    }
    for (std::size_t i = 0; i < d.positionDeltas.size(); ++i)
        if (!finite(d.positionDeltas[i]) || !finite(d.normalDeltas[i]))
            fail("morph delta " + std::to_string(i) + " is not finite");
}

} // namespace

void validateMesh(const Mesh& mesh, std::string_view source)
{
    const std::size_t n = mesh.positions.size();
    auto fail = [&](const std::string& reason) { throw Error::at(source, "mesh", reason); };
    if (mesh.normals.size() != n)
        fail(std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " positions");
    if (mesh.uvs.size() != n)
        fail(std::to_string(mesh.uvs.size()) + " UVs for " + std::to_string(n) + " positions");
    if (!mesh.lengthFactors.empty() && mesh.lengthFactors.size() != n)
        fail(std::to_string(mesh.lengthFactors.size()) + " length factors for " + std::to_string(n) +
             " positions");
    if (mesh.indices.size() % 3 != 0)
        fail("index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3");
    if (mesh.indices.empty())
        fail("no triangles");
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
            fail("index " + std::to_string(i) + " = " + std::to_string(mesh.indices[i]) +
                 " is beyond the vertex count " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite(mesh.positions[i]))
            fail("position " + std::to_string(i) + " is not finite");
        if (!finite(mesh.normals[i]))
            fail("normal " + std::to_string(i) + " is not finite");
        if (!std::isfinite(mesh.uvs[i].x) || !std::isfinite(mesh.uvs[i].y))
            fail("UV " + std::to_string(i) + " is not finite");
        if (!mesh.lengthFactors.empty() &&
            !(mesh.lengthFactors[i] >= 0.0f && std::isfinite(mesh.lengthFactors[i])))
            fail("length factor " + std::to_string(i) + " = " + std::to_string(mesh.lengthFactors[i]) +
                 " is not a finite value >= 0");
    }
    if (!mesh.tangents.empty() && mesh.tangents.size() != n)
        fail(std::to_string(mesh.tangents.size()) + " tangents for " + std::to_string(n) + " positions");
    for (std::size_t i = 0; i < mesh.tangents.size(); ++i) {
        const glm::vec4& t = mesh.tangents[i];
        if (!(finite(glm::vec3(t)) && std::abs(glm::length(glm::vec3(t)) - 1.0f) < 1e-3f &&
              (t.w == 1.0f || t.w == -1.0f)))
            fail("tangent " + std::to_string(i) + " is not a unit vector with handedness +1 or -1");
    }
    if (!(finite(mesh.up) && std::abs(glm::length(mesh.up) - 1.0f) < 1e-3f))
        fail("the up axis is not a unit vector");
    if (!(mesh.unitMetres > 0.0 && std::isfinite(mesh.unitMetres)))
        fail("the unit length " + std::to_string(mesh.unitMetres) + " m is not a finite value > 0");
    validateDeformation(mesh.deformation, n, fail);
    for (std::size_t i = 0; i < mesh.parts.size(); ++i) {
        const MeshPart& part = mesh.parts[i];
        if (std::size_t(part.firstIndex) + part.indexCount > mesh.indices.size() || part.indexCount % 3 != 0)
            fail("part " + std::to_string(i) + " is not a run of whole triangles in the index list");
        if (part.material < -1 || part.material >= int(mesh.materials.size()))
            fail("part " + std::to_string(i) + " refers to material " + std::to_string(part.material) +
                 " of " + std::to_string(mesh.materials.size()));
    }
    for (std::size_t i = 0; i < mesh.materials.size(); ++i) {
        const int image = mesh.materials[i].baseColourImage;
        if (image < -1 || image >= int(mesh.images.size()))
            fail("material " + std::to_string(i) + " refers to image " + std::to_string(image) + " of " +
                 std::to_string(mesh.images.size()));
    }
    for (std::size_t i = 0; i < mesh.images.size(); ++i)
        if (mesh.images[i].path.empty() && !mesh.images[i].bytes)
            fail("image " + std::to_string(i) + " has neither a file nor bytes");
}

bool MeshImage::operator==(const MeshImage& other) const
{
    const bool sameBytes = bytes == other.bytes || (bytes && other.bytes && *bytes == *other.bytes);
    return label == other.label && path == other.path && mimeType == other.mimeType && sameBytes;
}

} // namespace fur
