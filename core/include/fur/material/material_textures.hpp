#pragma once
// A preset's texture slots turned into images: files loaded (relative to the
// preset file), generators run, empty slots left empty.

#include <fur/image/image.hpp>
#include <fur/preset/preset.hpp>

#include <string>
#include <vector>

namespace fur {

struct MaterialTextures {
    Image diffuse;   // RGBA, or empty (white)
    Image alpha;     // 1 channel, or empty (opaque)
    Image length;    // 1 channel, or empty (unit length)
    Image direction; // 2 channels (red, green), or empty (no combing)
    // Per Mesh::materials entry its colour (fur/material/base_colours.hpp):
    // what parts without fur and a diffuse slot of source "mesh" draw. A
    // material past the end takes its factor alone.
    std::vector<Image> baseColours;
    std::vector<std::string> warnings;
};

// Throws fur::Error naming the slot ("/textures/alpha") and the file or
// generator on failure. `presetPath` resolves relative file paths.
Image loadSlot(const TextureSlot& slot, TextureUse use, const std::string& presetPath,
               const std::string& slotName, std::vector<std::string>* warnings = nullptr,
               int maxSize = 16384);
MaterialTextures loadMaterialTextures(const TextureSettings& textures, const std::string& presetPath,
                                      int maxSize = 16384);

} // namespace fur
