#pragma once
// Fins on the GPU (docs/strand-shape.md, "Fins"): the mesh's vertices
// twice, copied on the GPU, so that one vertex stands at a fin's root and
// its copy at the fin's tip, and two triangles per edge of the furred
// triangles. The shell program's FUR_FINS variant tells the two apart by
// gl_VertexID (the copies come from tipFirst on) and moves each as a shell
// at the root or the outermost shell's height: fins bend, sway, skin and
// morph with the fur. Made only for presets with fins, from the mesh on the
// GPU; the mesh's own buffers are not touched.

#include "gpu_mesh.hpp"

#include <cstdint>
#include <vector>

namespace fur::gl {

struct GpuFins {
    GpuMesh::Doubled doubled; // its index buffer holds the fins' triangles
    GLint tipFirst = 0;
    GLsizei indexCount = 0;
    // Per run of the mesh's furred triangles (GpuMesh::furRanges), that
    // run's fins in the index buffer: each edge once, in the first run that
    // has it.
    std::vector<GpuMesh::MaterialRange> ranges;
    std::vector<std::uint32_t> bareParts; // the mesh's arrangement the fins were made for
    std::vector<std::uint32_t> hiddenParts;
    bool arranged = false;

    static GpuFins upload(const GpuMesh& mesh);
    // The fins of `mesh`'s furred runs as it is arranged now (`mesh` is the
    // one this was made from); uploads only when the arrangement changed.
    // Returns whether it uploaded. Leaves the fins' vertex array bound.
    bool arrange(const GpuMesh& mesh);
};

} // namespace fur::gl
