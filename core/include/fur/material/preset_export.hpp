#pragma once
// The portable bundle: a preset JSON with every value resolved and its
// textures beside it, so another program can consume it without Fur Studio.

#include <fur/preset/preset.hpp>

#include <string>
#include <vector>

namespace fur {

struct ExportResult {
    std::string presetFile;         // the written JSON
    std::vector<std::string> files; // every file written, the JSON included
    std::vector<std::string> warnings;
};

// Writes <outDir>/<file-safe name>.json and its textures: generated slots are
// baked to PNG (diffuse.png, alpha.png, length.png), file slots are copied
// with their own format; the JSON's slots then name those files ({"source":
// "mesh"} stays: the mesh brings that colour). Creates
// outDir if needed. `presetPath` resolves the preset's relative file slots.
// Throws fur::Error naming the file that failed.
ExportResult exportPresetBundle(const Preset& preset, const std::string& presetPath,
                                const std::string& outDir);

// "Timber Wolf" -> "timber-wolf": lower case, runs of other characters as '-'.
std::string fileSafeName(const std::string& name);

} // namespace fur
