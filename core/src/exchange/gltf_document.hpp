#pragma once
// Internal to the glTF export: the document being written and its one
// binary buffer, from a glTF file as it is stored or from a built-in shape.

#include <fur/mesh/mesh.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fur::gltf {

// A glTF document with the GLB's one buffer (buffer 0) growing beside it.
class Document {
public:
    nlohmann::json root = nlohmann::json::object();
    std::vector<unsigned char> bin;

    // A buffer view of `bytes` appended to the buffer (8-byte aligned, so
    // every accessor in it stays aligned); `target` 34962 or 34963 where a
    // vertex attribute or index accessor reads it. Its index.
    int addView(std::span<const unsigned char> bytes, std::optional<int> target = std::nullopt);
    // An image of encoded `bytes` in a buffer view and a texture showing it:
    // the texture's index.
    int addTexture(std::span<const unsigned char> bytes, const std::string& mimeType,
                   const std::string& name);
    // Adds `name` to extensionsUsed unless it is there.
    void useExtension(const std::string& name);
    // "materials" etc. as an array, made where missing.
    nlohmann::json& array(const char* key);
    // The GLB: buffer 0's length set, the JSON and the buffer in their chunks.
    std::vector<unsigned char> glb();
};

// The file at `path` (.gltf or .glb) as stored, every buffer (the GLB's
// chunk, data URIs, files beside it) and every image with a URI gathered
// into the document's one buffer, its buffer views renumbered. Throws
// fur::Error naming the file for a buffer or image that cannot be read.
Document fileDocument(const std::string& path);

// A built-in shape as one node of one mesh and one material, in its own
// coordinates: positions, normals, UVs, tangents (MikkTSpace's where the
// shape has none, as the renderer makes them) and _FURLENGTH where it has
// length factors.
Document shapeDocument(const Mesh& mesh, const std::string& name);

// "image/png" or "image/jpeg" by the bytes' signature; "" for anything else.
std::string imageMimeType(std::span<const unsigned char> bytes);

} // namespace fur::gltf
