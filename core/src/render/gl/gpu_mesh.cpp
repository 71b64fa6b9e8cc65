#include "gpu_mesh.hpp"

#include <fur/base/error.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/uv_islands.hpp>
#include <fur/render/hidden_shells.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fur::gl {

namespace {

struct Vertex {
    float position[3];
    float normal[3];
    float uv[2];
    float length;
    float hiddenFacing; // attribute 10: hiddenShellClipFacing of the normal's lean off its faces
};

// Attributes 4-8 of a deforming mesh.
struct DeformationVertex {
    std::uint16_t joints[8];
    float weights[8];
    std::uint32_t morph[3]; // first delta, first weight, count
};

// `data` into `buffer` and `texture` (created on first use) as a buffer
// texture of `format`.
void fillBufferTexture(Buffer& buffer, Texture& texture, const std::vector<float>& data, GLenum format)
{
    if (!buffer)
        buffer = createBuffer();
    if (!texture)
        texture = createTexture();
    glBindBuffer(GL_TEXTURE_BUFFER, buffer.id());
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, texture.id());
    glTexBuffer(GL_TEXTURE_BUFFER, format, buffer.id());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

// Attributes 0-3 and 10 of the bound vertex array from `buffer` (Vertex records).
void vertexAttributes(GLuint buffer)
{
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    const auto attribute = [](GLuint location, GLint size, std::size_t offset) {
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                              reinterpret_cast<const void*>(offset));
    };
    attribute(0, 3, offsetof(Vertex, position));
    attribute(1, 3, offsetof(Vertex, normal));
    attribute(2, 2, offsetof(Vertex, uv));
    attribute(3, 1, offsetof(Vertex, length));
    attribute(10, 1, offsetof(Vertex, hiddenFacing));
}

// Attributes 4-8 of the bound vertex array from `buffer` (DeformationVertex records).
void deformationAttributes(GLuint buffer)
{
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    const auto offset = [](std::size_t o) { return reinterpret_cast<const void*>(o); };
    const GLsizei stride = sizeof(DeformationVertex);
    for (GLuint set = 0; set < 2; ++set) {
        glEnableVertexAttribArray(4 + set);
        glVertexAttribIPointer(4 + set, 4, GL_UNSIGNED_SHORT, stride,
                               offset(offsetof(DeformationVertex, joints) + set * 4 * sizeof(std::uint16_t)));
        glEnableVertexAttribArray(6 + set);
        glVertexAttribPointer(6 + set, 4, GL_FLOAT, GL_FALSE, stride,
                              offset(offsetof(DeformationVertex, weights) + set * 4 * sizeof(float)));
    }
    glEnableVertexAttribArray(8);
    glVertexAttribIPointer(8, 3, GL_UNSIGNED_INT, stride, offset(offsetof(DeformationVertex, morph)));
}

// Attribute 9 of the bound vertex array from `buffer` (xyz and handedness).
void tangentAttribute(GLuint buffer)
{
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(9);
    glVertexAttribPointer(9, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
}

// Attribute 11 of the bound vertex array from `buffer`: each vertex's UV
// island's mesh units per UV unit (fur/mesh/uv_islands.hpp).
void unitsPerUvAttribute(GLuint buffer)
{
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(11);
    glVertexAttribPointer(11, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
}

// A buffer holding `source`'s first `bytes` twice, one copy after the other.
Buffer twice(const Buffer& source, GLsizeiptr bytes)
{
    Buffer b = createBuffer();
    glBindBuffer(GL_COPY_WRITE_BUFFER, b.id());
    glBufferData(GL_COPY_WRITE_BUFFER, 2 * bytes, nullptr, GL_STATIC_DRAW);
    glBindBuffer(GL_COPY_READ_BUFFER, source.id());
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, bytes);
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, bytes, bytes);
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    return b;
}

void uploadDeformation(GpuMesh& g, const Mesh& mesh)
{
    const MeshDeformation& d = mesh.deformation;
    g.skinned = d.skinned();
    g.morphed = d.morphed();
    g.paletteSize = d.paletteSize;
    g.morphWeightCount = d.morphWeightCount;
    if (!d.any())
        return;
    std::vector<DeformationVertex> vertices(mesh.vertexCount());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        DeformationVertex& v = vertices[i];
        v = {};
        if (g.skinned)
            for (int k = 0; k < kMaxInfluences; ++k) {
                v.joints[k] = d.influences[i].joints[std::size_t(k)];
                v.weights[k] = d.influences[i].weights[std::size_t(k)];
            }
        if (g.morphed)
            v.morph[0] = d.morphs[i].firstDelta, v.morph[1] = d.morphs[i].firstWeight,
            v.morph[2] = d.morphs[i].count;
    }
    g.deformation = createBuffer();
    glBindBuffer(GL_ARRAY_BUFFER, g.deformation.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(DeformationVertex)), vertices.data(),
                 GL_STATIC_DRAW);
    deformationAttributes(g.deformation.id());
    if (g.morphed) {
        std::vector<float> deltas;
        deltas.reserve(d.positionDeltas.size() * 8 + 8);
        for (std::size_t i = 0; i < d.positionDeltas.size(); ++i) {
            const glm::vec3 p = d.positionDeltas[i], n = d.normalDeltas[i];
            deltas.insert(deltas.end(), {p.x, p.y, p.z, 0.0f, n.x, n.y, n.z, 0.0f});
        }
        if (deltas.empty())
            deltas.assign(8, 0.0f); // a buffer texture needs storage
        fillBufferTexture(g.morphDeltas, g.morphDeltaTexture, deltas, GL_RGBA32F);
    }
}

} // namespace

GpuMesh GpuMesh::upload(const Mesh& mesh)
{
    GpuMesh g;
    g.bounds = mesh.bounds();
    g.origin = g.bounds.empty() ? glm::dvec3(0.0) : g.bounds.centre();
    g.up = glm::dvec3(mesh.up);
    const HiddenShellSurface hidden = hiddenShellSurface(mesh);
    g.hiddenShellMesh = hidden.clippable;
    g.bendRadius = hidden.bendRadius;
    g.hasLengthFactors = mesh.hasLengthFactors();
    g.maxLengthFactor =
        g.hasLengthFactors ? *std::max_element(mesh.lengthFactors.begin(), mesh.lengthFactors.end()) : 1.0f;
    std::vector<Vertex> vertices(mesh.vertexCount());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const glm::vec3 p(glm::dvec3(mesh.positions[i]) - g.origin);
        vertices[i] = {{p.x, p.y, p.z},
                       {mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z},
                       {mesh.uvs[i].x, mesh.uvs[i].y},
                       g.hasLengthFactors ? mesh.lengthFactors[i] : 1.0f,
                       hidden.clipFacing[i]};
    }
    g.vertexArray = createVertexArray();
    g.vertices = createBuffer();
    g.indices = createBuffer();
    glBindVertexArray(g.vertexArray.id());
    glBindBuffer(GL_ARRAY_BUFFER, g.vertices.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    vertexAttributes(g.vertices.id());
    uploadDeformation(g, mesh);
    // Tangent frames (attribute 9) in their own buffer: only the grooming
    // variant reads them, so the others fetch nothing more.
    const std::vector<glm::vec4> tangents = tangentFrames(mesh);
    g.tangents = createBuffer();
    glBindBuffer(GL_ARRAY_BUFFER, g.tangents.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(tangents.size() * sizeof(glm::vec4)), tangents.data(),
                 GL_STATIC_DRAW);
    tangentAttribute(g.tangents.id());
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    g.indexCount = GLsizei(mesh.indices.size());
    g.furIndexCount = g.indexCount;
    g.deformationBounds = DeformationBounds(mesh);
    if (mesh.parts.size() > 1)
        for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
            std::vector<char> only(mesh.parts.size(), 0);
            only[p] = 1;
            g.partBounds.push_back(partsDeformationBounds(mesh, only));
        }
    g.storedIndices = mesh.indices;
    g.positions = mesh.positions;
    g.uvs = mesh.uvs;
    g.vertexCount = GLsizei(mesh.vertexCount());
    g.parts = mesh.parts;
    g.materials = mesh.materials;
    g.arrangedIndices = g.arrangement({}, {}); // the file's order, as uploaded: only the ranges are new
    return g;
}

GpuMesh::Doubled GpuMesh::doubled() const
{
    Doubled d;
    d.vertexArray = createVertexArray();
    glBindVertexArray(d.vertexArray.id());
    d.vertices = twice(vertices, GLsizeiptr(vertexCount) * GLsizeiptr(sizeof(Vertex)));
    vertexAttributes(d.vertices.id());
    if (deformation) {
        d.deformation = twice(deformation, GLsizeiptr(vertexCount) * GLsizeiptr(sizeof(DeformationVertex)));
        deformationAttributes(d.deformation.id());
    }
    d.tangents = twice(tangents, GLsizeiptr(vertexCount) * GLsizeiptr(sizeof(glm::vec4)));
    tangentAttribute(d.tangents.id());
    if (unitsPerUv) {
        d.unitsPerUv = twice(unitsPerUv, GLsizeiptr(vertexCount) * GLsizeiptr(sizeof(float)));
        unitsPerUvAttribute(d.unitsPerUv.id());
    }
    d.indices = createBuffer();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.indices.id());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return d;
}

bool GpuMesh::ensureUnitsPerUv()
{
    glBindVertexArray(vertexArray.id());
    if (unitsPerUv)
        return false;
    // Islands in the stored order of the triangles, which the parts' ranges index.
    const std::vector<float> values = findUvIslands(positions, uvs, storedIndices, parts).vertexUnitsPerUv();
    unitsPerUv = createBuffer();
    glBindBuffer(GL_ARRAY_BUFFER, unitsPerUv.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(float)), values.data(), GL_STATIC_DRAW);
    unitsPerUvAttribute(unitsPerUv.id());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return true;
}

bool GpuMesh::arrangeParts(const std::vector<std::uint32_t>& bare, const std::vector<std::uint32_t>& hidden)
{
    if (bare == bareParts && hidden == hiddenParts)
        return false;
    for (const auto& [list, what] : {std::pair{&bare, "bare parts"}, std::pair{&hidden, "hidden parts"}})
        for (std::size_t i = 0; i < list->size(); ++i)
            if ((*list)[i] >= parts.size() || (i > 0 && (*list)[i] <= (*list)[i - 1]))
                throw Error::at("renderer", what,
                                "part " + std::to_string((*list)[i]) +
                                    " is out of range or out of order (the mesh has " +
                                    std::to_string(parts.size()) + " parts)");
    arrangedIndices = arrangement(bare, hidden);
    glBindVertexArray(vertexArray.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.id());
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, GLsizeiptr(arrangedIndices.size() * sizeof(std::uint32_t)),
                    arrangedIndices.data());
    bareParts = bare;
    hiddenParts = hidden;
    return true;
}

std::vector<std::uint32_t> GpuMesh::arrangement(const std::vector<std::uint32_t>& bare,
                                                const std::vector<std::uint32_t>& hidden)
{
    std::vector<std::uint32_t> arranged;
    furRanges.clear();
    bareRanges.clear();
    // Appends a run of triangles of `material`, joining the last range when
    // it has the same material (the file's order is kept).
    const auto append = [&](std::vector<MaterialRange>& ranges, std::uint32_t first, std::uint32_t count,
                            int material) {
        if (count == 0)
            return;
        if (!ranges.empty() && ranges.back().material == material &&
            ranges.back().first + ranges.back().count == GLsizei(arranged.size()))
            ranges.back().count += GLsizei(count);
        else
            ranges.push_back({GLsizei(arranged.size()), GLsizei(count), material});
        arranged.insert(arranged.end(), storedIndices.begin() + first, storedIndices.begin() + first + count);
    };
    if (parts.empty()) {
        arranged = storedIndices;
        if (indexCount > 0)
            furRanges.push_back({0, indexCount, -1});
        furIndexCount = indexCount;
        return arranged;
    }
    if (bare.empty() && hidden.empty()) {
        // The file's order: a frame as if parts did not exist; the furred
        // ranges say which material each run of it has.
        std::vector<int> materialOf(storedIndices.size() / 3, -1);
        for (const MeshPart& part : parts)
            for (std::uint32_t t = part.firstIndex / 3; t < (part.firstIndex + part.indexCount) / 3; ++t)
                materialOf[t] = part.material;
        for (std::size_t t = 0; t < materialOf.size(); ++t)
            append(furRanges, std::uint32_t(t * 3), 3, materialOf[t]);
        furIndexCount = indexCount;
        return arranged;
    }
    // 0 furred, 1 bare, 2 hidden (left out).
    std::vector<char> isBare(parts.size(), 0);
    for (const std::uint32_t p : bare)
        isBare[p] = 1;
    for (const std::uint32_t p : hidden)
        isBare[p] = 2;
    for (std::size_t p = 0; p < parts.size(); ++p)
        if (isBare[p] == 0)
            append(furRanges, parts[p].firstIndex, parts[p].indexCount, parts[p].material);
    furIndexCount = GLsizei(arranged.size());
    // One draw per material among the bare parts (-1: glTF's default, white).
    for (int material = -1; material < int(materials.size()); ++material)
        for (std::size_t p = 0; p < parts.size(); ++p)
            if (isBare[p] == 1 && parts[p].material == material)
                append(bareRanges, parts[p].firstIndex, parts[p].indexCount, material);
    return arranged;
}

void GpuMesh::uploadPose(const Pose& pose, const Pose* past)
{
    if (pose.empty())
        return;
    if (skinned) {
        // Per entry: T(-origin) * P * T(origin) as three rows, then the rows
        // of the inverse transpose of P's linear part (for normals).
        std::vector<float> texels;
        texels.reserve(pose.palette.size() * 24 * (past ? 2 : 1));
        const glm::dmat4 toOrigin = glm::translate(glm::dmat4(1.0), origin);
        const glm::dmat4 fromOrigin = glm::translate(glm::dmat4(1.0), -origin);
        const auto add = [&](const Pose& q) {
            for (const glm::dmat4& p : q.palette) {
                const glm::dmat4 m = fromOrigin * p * toOrigin;
                for (int r = 0; r < 3; ++r)
                    for (int c = 0; c < 4; ++c)
                        texels.push_back(float(m[c][r]));
                const glm::dmat3 linear(p);
                const double det = glm::determinant(linear);
                const glm::dmat3 n = std::abs(det) > 1e-300 ? glm::transpose(glm::inverse(linear)) : linear;
                for (int r = 0; r < 3; ++r) {
                    for (int c = 0; c < 3; ++c)
                        texels.push_back(float(n[c][r]));
                    texels.push_back(0.0f);
                }
            }
        };
        add(pose);
        if (past)
            add(*past);
        fillBufferTexture(palette, paletteTexture, texels, GL_RGBA32F);
    }
    if (morphed) {
        std::vector<float> weights(pose.morphWeights.begin(), pose.morphWeights.end());
        if (past)
            weights.insert(weights.end(), past->morphWeights.begin(), past->morphWeights.end());
        if (weights.empty())
            weights.push_back(0.0f); // a buffer texture needs storage
        fillBufferTexture(morphWeights, morphWeightTexture, weights, GL_R32F);
    }
}

Bounds GpuMesh::furredBounds(const Pose* pose) const
{
    return furredBounds(bareParts, hiddenParts, pose);
}

Bounds GpuMesh::furredBounds(const std::vector<std::uint32_t>& bare, const std::vector<std::uint32_t>& hidden,
                             const Pose* pose) const
{
    const auto listed = [](const std::vector<std::uint32_t>& list, std::size_t p) {
        return std::binary_search(list.begin(), list.end(), std::uint32_t(p));
    };
    Bounds furred;
    for (std::size_t p = 0; p < partBounds.size(); ++p)
        if (!listed(bare, p) && !listed(hidden, p))
            furred.extend(partBounds[p].at(pose ? *pose : Pose{}));
    if (!furred.empty())
        return furred;
    return pose ? deformationBounds.at(*pose) : bounds;
}

} // namespace fur::gl
