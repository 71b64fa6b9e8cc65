#pragma once
// Internal to the glTF importer: reading a .gltf/.glb into a tinygltf::Model
// that holds only what geometry needs.

// tinygltf's implementation lives in the shared libtinygltf; this is only its
// declarations (TINYGLTF_IMPLEMENTATION stays undefined).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop

#include <fur/mesh/mesh.hpp>

#include <string>
#include <vector>

namespace fur::gltf {

struct LoadedModel {
    tinygltf::Model model;
    std::vector<std::string> warnings;
    // Per glTF material: its name ("" where unnamed), base colour factor and
    // texture (into `images`), as gltf_materials.hpp reads them.
    std::vector<MeshMaterial> materials;
    std::vector<MeshImage> images;
};

// Reads `path` (.gltf with embedded or external buffers, or .glb), checks the
// container and JSON, removes images, textures, materials (their names,
// base colours and base colour images kept) and cameras before tinygltf sees them (so they are never read or
// decoded, and a broken one cannot fail the geometry), then lets tinygltf load buffers and parse the rest.
// Throws fur::Error naming `path` and the reason.
LoadedModel loadModel(const std::string& path);

} // namespace fur::gltf
