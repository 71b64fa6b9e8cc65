#pragma once
// The portable bundle: a preset JSON with every value resolved and its
// textures beside it, so another program can consume it without Fur Studio.

#include <fur/image/image.hpp>
#include <fur/preset/preset.hpp>

#include <string>
#include <vector>

namespace fur {

struct ExportResult {
    std::string presetFile;         // the written JSON
    std::vector<std::string> files; // every file written, the JSON included
    std::vector<std::string> warnings;
};

// Images a preset's file slots stand for that are not (yet) on disk as they
// are: the editor's painted maps while the author paints.
struct UnsavedSlotImages {
    const Image* length = nullptr;    // 1 channel
    const Image* direction = nullptr; // 2 channels
};

// Writes <outDir>/<jsonName>.json (by default the preset's file-safe name) and its textures: generated slots
// are baked to PNG (diffuse.png, alpha.png, length.png), file slots are copied with their own format, and a
// slot given in `unsaved` is written from that image as a 16-bit PNG (length.png, direction.png); the JSON's
// slots then name those files ({"source": "mesh"} stays: the mesh brings that colour). Creates outDir if
// needed. `presetPath` resolves the preset's relative file slots. Throws fur::Error naming the file that
// failed.
ExportResult exportPresetBundle(const Preset& preset, const std::string& presetPath,
                                const std::string& outDir, const UnsavedSlotImages& unsaved = {},
                                const std::string& jsonName = {});

// "Timber Wolf" -> "timber-wolf": lower case, runs of other characters as '-'.
std::string fileSafeName(const std::string& name);

} // namespace fur
