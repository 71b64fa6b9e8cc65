#pragma once
// Fins on the GPU (docs/strand-shape.md, "Fins"): the mesh's vertices
// uploaded twice, so that one vertex stands at a fin's root and its copy at
// the fin's tip, and two triangles per edge of the furred triangles. The
// shell program's FUR_FINS variant tells the two apart by gl_VertexID (the
// copies come from tipFirst on) and moves each as a shell at height 0 or 1:
// fins bend, sway, skin and morph with the fur. Built only for presets with
// fins; the mesh's own buffers are not touched.

#include "gpu_mesh.hpp"

#include <fur/mesh/mesh.hpp>

#include <cstdint>
#include <vector>

namespace fur::gl {

struct GpuFins {
    GpuMesh doubled; // the vertices twice; its index buffer holds the fins' triangles
    GLint tipFirst = 0;
    std::vector<glm::vec3> positions; // the mesh's, for its edges
    // Per run of the mesh's furred triangles (GpuMesh::furRanges), that
    // run's fins in the index buffer: each edge once, in the first run that
    // has it.
    std::vector<GpuMesh::MaterialRange> ranges;
    std::vector<std::uint32_t> bareParts; // the mesh's arrangement the fins were made for
    bool arranged = false;

    static GpuFins upload(const Mesh& mesh);
    // The fins of `mesh`'s furred runs as it is arranged now (`mesh` is the
    // one this was uploaded from); uploads only when the arrangement
    // changed. Returns whether it uploaded. Leaves the fins' vertex array bound.
    bool arrange(const GpuMesh& mesh);
};

} // namespace fur::gl
