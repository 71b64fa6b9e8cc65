#pragma once
// glTF 2.0 (.gltf with external or embedded buffers, .glb) to one Mesh.

#include <fur/mesh/mesh.hpp>

#include <string>
#include <vector>

namespace fur {

struct ImportedMesh {
    Mesh mesh;
    std::vector<std::string> warnings;
    std::vector<std::string>
        attributes; // e.g. "POSITION", "NORMAL (generated)", "TEXCOORD_0", "COLOR_0 as length"
    // Triangle primitives imported, counted per node instance: a mesh used
    // by two nodes counts twice.
    std::size_t primitiveCount = 0;
};

// The default scene (or scene 0, or every root node when there is no scene)
// flattened with its node transforms. UVs keep glTF's convention (v = 0 at
// the image's top row, which is how the renderer uploads images). The fur
// length per vertex is `_FURLENGTH`, else the red channel of `COLOR_0`. Throws fur::Error naming the file and
// the reason for any bad input; never decodes images.
ImportedMesh importGltf(const std::string& path);

} // namespace fur
