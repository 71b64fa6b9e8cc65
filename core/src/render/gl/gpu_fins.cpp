#include "gpu_fins.hpp"

#include <fur/mesh/mesh_edges.hpp>

#include <span>

namespace fur::gl {

GpuFins GpuFins::upload(const GpuMesh& mesh)
{
    GpuFins f;
    f.doubled = mesh.doubled();
    f.tipFirst = GLint(mesh.vertexCount);
    return f;
}

bool GpuFins::arrange(const GpuMesh& mesh)
{
    if (arranged && bareParts == mesh.bareParts && hiddenParts == mesh.hiddenParts)
        return false;
    const std::span<const std::uint32_t> furred(mesh.arrangedIndices.data(), std::size_t(mesh.furIndexCount));
    const std::vector<MeshEdge> edges = meshEdges(mesh.positions, furred);
    const auto tip = std::uint32_t(tipFirst);
    std::vector<std::uint32_t> indices;
    indices.reserve(edges.size() * 6);
    ranges.clear();
    // The edges come in the order of their first triangle, so each run's
    // are consecutive.
    std::size_t e = 0;
    for (const GpuMesh::MaterialRange& run : mesh.furRanges) {
        GpuMesh::MaterialRange range{GLsizei(indices.size()), 0, run.material};
        while (e < edges.size() && GLsizei(edges[e].triangle) * 3 < run.first + run.count) {
            const std::uint32_t a = edges[e].a, b = edges[e].b;
            indices.insert(indices.end(), {a, b, b + tip, a, b + tip, a + tip});
            ++e;
        }
        range.count = GLsizei(indices.size()) - range.first;
        ranges.push_back(range);
    }
    glBindVertexArray(doubled.vertexArray.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, doubled.indices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    indexCount = GLsizei(indices.size());
    bareParts = mesh.bareParts;
    hiddenParts = mesh.hiddenParts;
    arranged = true;
    return true;
}

} // namespace fur::gl
