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

#include <span>
#include <string>
#include <string_view>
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

// The file's bytes; throws fur::Error naming `path` when it is missing, not
// a regular file, unreadable or larger than glTF's 4 GiB.
std::vector<unsigned char> readFile(const std::string& path);

// A .gltf's JSON, or a .glb's JSON chunk and BIN chunk, viewing `bytes`.
struct Parts {
    std::string_view json;
    std::span<const unsigned char> bin;
    bool binary = false;
};
// The GLB container checked by us, so a truncated or lying header gives a
// precise message rather than tinygltf's "Invalid glTF binary.".
Parts splitGlb(std::span<const unsigned char> bytes, const std::string& path);
// A GLB (by its magic) split by splitGlb, else the whole text as JSON.
Parts splitGltf(std::span<const unsigned char> bytes, const std::string& path);
// A GLB of `json` (padded with spaces) and `bin` (padded with zeros; no BIN
// chunk when empty). tinygltf only reads the BIN chunk out of a whole GLB,
// so the importer's stripped JSON goes back into one too.
std::vector<unsigned char> buildGlb(const std::string& json, std::span<const unsigned char> bin);

// Reads `path` (.gltf with embedded or external buffers, or .glb), checks the
// container and JSON, removes images, textures, materials (their names,
// base colours and base colour images kept) and cameras before tinygltf sees them (so they are never read or
// decoded, and a broken one cannot fail the geometry), then lets tinygltf load buffers and parse the rest.
// Throws fur::Error naming `path` and the reason.
LoadedModel loadModel(const std::string& path);

} // namespace fur::gltf
