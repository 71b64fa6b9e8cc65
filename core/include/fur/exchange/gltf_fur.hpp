#pragma once
// Fur taken out of the tool and back: a glTF 2.0 binary whose furred
// materials carry the whole preset in the FURSTUDIO_shell_fur extension,
// with KHR_materials_sheen as what a viewer without it shows
// (docs/gltf-extension.md).

#include <fur/material/preset_export.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/fur_scale.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fur {

struct GltfFurExport {
    std::string mesh = "box"; // a built-in shape's name or a .gltf/.glb file
    // Which parts grow fur, as fur/mesh/fur_parts.hpp's bareParts takes them.
    std::vector<std::string> furOn, furOff;
    // Or the parts without fur by index (sorted), as the editor's outline
    // sets them: when given, furOn and furOff are not read.
    std::optional<std::vector<std::uint32_t>> bareParts;
    std::optional<FurScale> furScale; // unset: the mesh's default
};

struct GltfFurExportResult {
    std::size_t furredMaterials = 0;
    double furScale = 1.0;        // mesh units per preset unit, as written
    std::size_t bytes = 0;        // the .glb's size
    glm::dvec3 up{0.0, 1.0, 0.0}; // the mesh's up axis (Mesh::up): the stage stands on it
    std::vector<std::string> warnings;
};

// Writes `outGlb` (atomically): the mesh as the file stores it (every node,
// skin, clip, morph target and extension kept; its buffers and images
// gathered into the GLB's one buffer), or a built-in shape in its own
// coordinates. Each material of a furred part carries the extension (a
// material shared with bare parts is copied for the furred ones; a part
// without material gets one) holding the preset with every texture slot as a
// glTF texture of the GLB (generated ones baked at their size as the bundle
// export bakes them, fur/material/preset_export.hpp), the fur scale and,
// for a built-in shape, its up axis. Throws fur::Error naming the file and
// the reason: a mesh or texture that cannot be read, a name that matches no
// part, a mesh drawn by two nodes of which one has fur and one not.
// `unsaved`: the editor's painted maps as they are now, saved or not.
GltfFurExportResult exportFurGltf(const Preset& preset, const std::string& presetPath,
                                  const GltfFurExport& options, const std::string& outGlb,
                                  const UnsavedSlotImages& unsaved = {});

// What an imported file's FURSTUDIO_shell_fur says.
struct EmbeddedFur {
    Preset preset; // its texture slots name files of the embedded images (embeddedTextureFolder)
    double furScale = 1.0;
    std::vector<std::uint32_t> bareParts; // the parts whose material has no fur, sorted
    std::vector<std::string> warnings;
};

// nullopt when no part's material has the extension. Its texture slots'
// images are written once, under their content's hash, to
// embeddedTextureFolder(), so the preset names them as files like any
// other. Throws fur::Error naming `path` and the JSON place for an
// extension that does not hold a valid preset, or a texture that is not there.
std::optional<EmbeddedFur> readEmbeddedFur(const Mesh& mesh, const std::string& path);

// The extension's JSON Schema (draft 2020-12), its preset part made from
// the preset field table: docs/gltf/FURSTUDIO_shell_fur.schema.json.
std::string furExtensionSchema();

// $FUR_EMBEDDED_TEXTURES, else $XDG_CACHE_HOME/furstudio/embedded-textures,
// else ~/.cache/furstudio/embedded-textures, else the system's temporary folder's.
std::string embeddedTextureFolder();

} // namespace fur
