#pragma once
// glTF 2.0 (.gltf with external or embedded buffers, .glb) to one Mesh.

#include <fur/mesh/mesh.hpp>
#include <fur/mesh/rig.hpp>

#include <string>
#include <vector>

namespace fur {

// One scene node that draws a mesh, for listings (fur info, the editor).
struct ImportedPart {
    std::string node; // names as in the file; "" where unnamed
    std::string mesh;
    std::vector<std::string> materials; // per primitive
    std::size_t morphTargets = 0;
    int skin = -1; // index into ImportedMesh::skins, -1 when not skinned
};

struct ImportedSkin {
    std::string name;
    std::size_t joints = 0;
};

struct ImportedMesh {
    Mesh mesh;
    // Skins, node tree and clips (empty for a static file): rig.pose(clip,
    // time) is the FrameParams::pose for mesh.
    Rig rig;
    std::vector<ImportedPart> parts;
    std::vector<ImportedSkin> skins;
    std::vector<std::string> warnings;
    std::vector<std::string>
        attributes; // e.g. "POSITION", "NORMAL (generated)", "TEXCOORD_0", "COLOR_0 as length"
    // Triangle primitives imported, counted per node instance: a mesh used
    // by two nodes counts twice.
    std::size_t primitiveCount = 0;
};

// The default scene (or scene 0, or every root node when there is no scene)
// flattened with its node transforms. Skinned primitives keep their bound
// positions (the skinned node's own transform is ignored, as glTF requires:
// the joints place them) and parts under animated nodes their node's space;
// both move with the rig's poses. A bad skin (a joint index past the joint
// list, weights that sum to 0) leaves its primitive in the rest pose with a
// warning that names it; a bad animation channel is skipped with a warning.
// mesh.up is +Y. UVs keep glTF's convention (v = 0 at
// the image's top row, which is how the renderer uploads images). The fur
// length per vertex is `_FURLENGTH`, else the red channel of `COLOR_0`. Throws fur::Error naming the file and
// the reason for any bad input; never decodes images.
ImportedMesh importGltf(const std::string& path);

} // namespace fur
