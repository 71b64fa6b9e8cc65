#include "shown_triangles.hpp"

#include <algorithm>

namespace furstudio {

ShownTriangles shownTriangles(const fur::Mesh& mesh, const std::vector<std::uint32_t>& hidden)
{
    ShownTriangles shown;
    if (mesh.parts.empty()) {
        shown.indices = mesh.indices;
        shown.partOf.assign(mesh.indices.size() / 3, -1);
        return shown;
    }
    for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
        if (std::binary_search(hidden.begin(), hidden.end(), std::uint32_t(p)))
            continue;
        const fur::MeshPart& part = mesh.parts[p];
        shown.indices.insert(shown.indices.end(), mesh.indices.begin() + part.firstIndex,
                             mesh.indices.begin() + part.firstIndex + part.indexCount);
        shown.partOf.insert(shown.partOf.end(), part.indexCount / 3, int(p));
    }
    return shown;
}

} // namespace furstudio
