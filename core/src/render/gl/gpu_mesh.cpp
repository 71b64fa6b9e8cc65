#include "gpu_mesh.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace fur::gl {

namespace {

struct Vertex {
    float position[3];
    float normal[3];
    float uv[2];
    float length;
};

} // namespace

GpuMesh GpuMesh::upload(const Mesh& mesh)
{
    GpuMesh g;
    g.bounds = mesh.bounds();
    g.origin = g.bounds.empty() ? glm::dvec3(0.0) : g.bounds.centre();
    g.hasLengthFactors = mesh.hasLengthFactors();
    g.maxLengthFactor =
        g.hasLengthFactors ? *std::max_element(mesh.lengthFactors.begin(), mesh.lengthFactors.end()) : 1.0f;
    std::vector<Vertex> vertices(mesh.vertexCount());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const glm::vec3 p(glm::dvec3(mesh.positions[i]) - g.origin);
        vertices[i] = {{p.x, p.y, p.z},
                       {mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z},
                       {mesh.uvs[i].x, mesh.uvs[i].y},
                       g.hasLengthFactors ? mesh.lengthFactors[i] : 1.0f};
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
    const auto attribute = [](GLuint location, GLint size, std::size_t offset) {
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                              reinterpret_cast<const void*>(offset));
    };
    attribute(0, 3, offsetof(Vertex, position));
    attribute(1, 3, offsetof(Vertex, normal));
    attribute(2, 2, offsetof(Vertex, uv));
    attribute(3, 1, offsetof(Vertex, length));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    g.indexCount = GLsizei(mesh.indices.size());
    return g;
}

} // namespace fur::gl
