#pragma once
// The triangles of the parts the viewport draws (Isolate hides the others):
// what a click picks among and what the brush paints on.
#include <fur/mesh/mesh.hpp>

#include <cstdint>
#include <vector>

namespace furstudio {

struct ShownTriangles {
    std::vector<std::uint32_t> indices; // the file's order, hidden parts left out
    std::vector<int> partOf;            // per triangle: its part (-1 for a mesh without parts)
};

// `hidden`: sorted part indices.
ShownTriangles shownTriangles(const fur::Mesh& mesh, const std::vector<std::uint32_t>& hidden);

} // namespace furstudio
