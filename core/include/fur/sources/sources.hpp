#pragma once
// Resolving what a user names on a command line or in a dialog: a built-in
// preset or a preset file, a built-in shape or a glTF file.

#include <fur/mesh/gltf_import.hpp>
#include <fur/preset/preset.hpp>

#include <string>

namespace fur {

struct PresetSource {
    Preset preset;
    std::string path; // the file it came from; empty for a built-in
};

// A built-in preset's id or name ("leopard", "Timber Wolf"), else a file.
PresetSource loadPresetByNameOrFile(const std::string& nameOrPath);

// A built-in shape ("box", "sphere", "torus", "plane"), else a .gltf/.glb file.
ImportedMesh loadMeshByNameOrFile(const std::string& nameOrPath);
bool isBuiltinShapeName(const std::string& name);

} // namespace fur
