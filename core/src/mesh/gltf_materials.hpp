#pragma once
// Internal to the glTF importer: materials and the images their base colour
// names, read from the JSON before tinygltf sees it (tinygltf never opens or
// decodes an image; fur/material/base_colours.hpp decodes one when drawn).

#include <fur/mesh/mesh.hpp>

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace fur::gltf {

struct MaterialsRead {
    std::vector<MeshMaterial> materials; // per glTF material
    std::vector<MeshImage> images;       // those the materials name, in first-use order
    // Images stored in a buffer view: their bytes are copied once tinygltf
    // has loaded the buffers (attachBufferViewImages).
    struct PendingView {
        std::size_t image = 0; // into images
        int bufferView = -1;
    };
    std::vector<PendingView> pending;
};

// Names, base colour factors (not four numbers in [0, 1]: white, with a
// warning) and base colour textures: texture -> image -> a data URI
// (decoded here), a relative file URI (resolved against `path`'s folder,
// percent-decoded) or a buffer view. A texture that cannot be followed (an
// index out of range, a texCoord other than 0, an image only an extension
// provides, an absolute URI) is dropped with a warning naming the material;
// the factor alone colours the part.
MaterialsRead readMaterials(const nlohmann::json& doc, const std::string& path,
                            std::vector<std::string>& warnings);

// glTF URIs are RFC 3986 references: "my%20skin.png" names "my skin.png".
std::string percentDecoded(const std::string& uri);

// The pending buffer-view images' bytes from tinygltf's loaded buffers; a
// view out of range drops the texture with a warning.
void attachBufferViewImages(MaterialsRead& read, const tinygltf::Model& model,
                            std::vector<std::string>& warnings);

} // namespace fur::gltf
