#pragma once
// A mesh on the GPU: one interleaved vertex buffer, one index buffer, one
// vertex array. Positions are stored relative to the bounds centre so that
// a mesh far from the origin keeps float precision; the renderer adds the
// centre back in the double-precision model matrix.

#include "gl_handle.hpp"

#include <fur/mesh/mesh.hpp>

#include <glm/vec3.hpp>

namespace fur::gl {

struct GpuMesh {
    VertexArray vertexArray;
    Buffer vertices;
    Buffer indices;
    GLsizei indexCount = 0;
    glm::dvec3 origin{0.0}; // subtracted from every position before upload
    Bounds bounds;
    bool hasLengthFactors = false;
    float maxLengthFactor = 1.0f;

    static GpuMesh upload(const Mesh& mesh);
};

} // namespace fur::gl
