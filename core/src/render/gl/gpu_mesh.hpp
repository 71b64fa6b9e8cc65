#pragma once
// A mesh on the GPU: one interleaved vertex buffer, one index buffer, one
// vertex array. Positions are stored relative to the bounds centre so that
// a mesh far from the origin keeps float precision; the renderer adds the
// centre back in the double-precision model matrix.

#include "gl_handle.hpp"

#include <fur/mesh/mesh.hpp>
#include <fur/mesh/pose.hpp>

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
    // Deformation (fur/mesh/deformation.hpp): attributes 4-8 in their own
    // buffer, the morph deltas as a buffer texture; the pose's palette and
    // weights go up per frame into the dynamic buffers.
    bool skinned = false;
    bool morphed = false;
    std::size_t paletteSize = 0;
    std::size_t morphWeightCount = 0;
    Buffer deformation;
    Buffer morphDeltas;
    Texture morphDeltaTexture;
    Buffer palette;
    Texture paletteTexture;
    Buffer morphWeights;
    Texture morphWeightTexture;
    DeformationBounds deformationBounds;

    // The pose into the palette and weight buffer textures (composed in
    // double relative to `origin`, then rounded); a no-op for an empty pose.
    void uploadPose(const Pose& pose);

    static GpuMesh upload(const Mesh& mesh);
};

} // namespace fur::gl
