#pragma once
// A mesh on the GPU: one interleaved vertex buffer, one index buffer, one
// vertex array. Positions are stored relative to the bounds centre so that
// a mesh far from the origin keeps float precision; the renderer adds the
// centre back in the double-precision model matrix.

#include "gl_handle.hpp"

#include <fur/mesh/mesh.hpp>
#include <fur/mesh/pose.hpp>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace fur::gl {

struct GpuMesh {
    VertexArray vertexArray;
    Buffer vertices;
    Buffer indices;
    GLsizei indexCount = 0;
    GLsizei vertexCount = 0;
    std::vector<glm::vec3> positions; // as the mesh stores them (where fins stand: their edges)
    glm::dvec3 origin{0.0};           // subtracted from every position before upload
    Bounds bounds;
    glm::dvec3 up{0.0, 0.0, 1.0}; // the mesh's up axis: gravity's default is against it
    // Closed, facing out and without sharp creases (hiddenShellMesh): from
    // outside, the shells of its faces turned well away lie behind its near
    // side (fur/render/hidden_shells.hpp; each vertex's clip facing is
    // attribute 10).
    bool hiddenShellMesh = false;
    double bendRadius = 0.0; // its tightest bend (HiddenShellSurface): how long fur may be for the clip
    bool hasLengthFactors = false;
    float maxLengthFactor = 1.0f;
    // Deformation (fur/mesh/deformation.hpp): attributes 4-8 in their own
    // buffer, the morph deltas as a buffer texture; the pose's palette and
    // weights go up per frame into the dynamic buffers.
    bool skinned = false;
    bool morphed = false;
    std::size_t paletteSize = 0;
    std::size_t morphWeightCount = 0;
    Buffer tangents; // attribute 9: xyz and handedness (fur/mesh/mesh.hpp)
    // Attribute 11, the vertex's UV island's mesh units per UV unit
    // (fur/mesh/uv_islands.hpp): made on the first frame tiled by real size
    // (ensureUnitsPerUv), from the mesh's UVs kept for it.
    Buffer unitsPerUv;
    std::vector<glm::vec2> uvs;
    Buffer deformation;
    Buffer morphDeltas;
    Texture morphDeltaTexture;
    Buffer palette;
    Texture paletteTexture;
    Buffer morphWeights;
    Texture morphWeightTexture;
    DeformationBounds deformationBounds;
    // Each part's vertices' bounds in any pose (a mesh of several parts),
    // for the shown furred parts' (furredBounds).
    std::vector<DeformationBounds> partBounds;

    // Fur on some parts only: the index buffer reordered so the furred
    // triangles come first (the shells and the fur's base draw them), then
    // the bare parts' triangles by material. Each is split into runs of one
    // material (in the file's order for the fur), so a diffuse slot of
    // source "mesh" and the bare parts bind each material's colour.
    struct MaterialRange {
        GLsizei first = 0; // in indices
        GLsizei count = 0;
        int material = -1; // into materials; -1: glTF's default (white)
    };
    std::vector<std::uint32_t> storedIndices; // kept on the CPU to reorder
    std::vector<MeshPart> parts;
    std::vector<MeshMaterial> materials;
    std::vector<std::uint32_t> bareParts;       // as arranged now
    std::vector<std::uint32_t> hiddenParts;     // ... left out of the index buffer
    std::vector<std::uint32_t> arrangedIndices; // the index buffer as arranged now (the fins' edges)
    GLsizei furIndexCount = 0;
    std::vector<MaterialRange> furRanges;
    std::vector<MaterialRange> bareRanges;
    // Arranges the index buffer for `bare` (sorted part indices), leaving
    // out `hidden`'s triangles; returns whether it had to upload. Leaves the
    // mesh's vertex array bound. Throws fur::Error for a part out of range.
    bool arrangeParts(const std::vector<std::uint32_t>& bare, const std::vector<std::uint32_t>& hidden = {});
    // The bounds of the parts with fur as arranged now (neither bare nor
    // hidden) in `pose` (null: at rest); the whole mesh's when there are no
    // parts or none has fur.
    Bounds furredBounds(const Pose* pose) const;
    // ... of the parts neither in `bare` nor in `hidden` (sorted), whatever
    // the arrangement.
    Bounds furredBounds(const std::vector<std::uint32_t>& bare, const std::vector<std::uint32_t>& hidden,
                        const Pose* pose) const;

    // The pose into the palette and weight buffer textures (composed in
    // double relative to `origin`, then rounded), followed by `past` when
    // there is one (the motion bend's); a no-op for an empty pose.
    void uploadPose(const Pose& pose, const Pose* past = nullptr);

    static GpuMesh upload(const Mesh& mesh);

    // Makes attribute 11 where it is not yet (the islands found once per
    // mesh); returns whether it did, when a doubled() copy made before lacks
    // it. Leaves the mesh's vertex array bound.
    bool ensureUnitsPerUv();

    // The vertices twice in a vertex array of their own, vertex i + n a
    // copy of vertex i (n = vertexCount), copied on the GPU, with attributes
    // as this mesh's, and an empty index buffer bound to it (the fins':
    // gpu_fins.hpp). The pose's buffer textures serve the copies as well:
    // their morph ranges are the originals'; attribute 11 where the mesh has
    // it. Leaves its vertex array bound.
    struct Doubled {
        VertexArray vertexArray;
        Buffer vertices, deformation, tangents, unitsPerUv, indices;
    };
    Doubled doubled() const;

private:
    // The indices in the order for `bare`, setting the ranges.
    std::vector<std::uint32_t> arrangement(const std::vector<std::uint32_t>& bare,
                                           const std::vector<std::uint32_t>& hidden);
};

} // namespace fur::gl
