#pragma once
// A preset's texture slots turned into images: files loaded (relative to the
// preset file), generators run, empty slots left empty.

#include <fur/image.hpp>
#include <fur/preset.hpp>

#include <map>
#include <string>
#include <vector>

namespace fur {

struct MaterialTextures {
    Image diffuse; // RGBA, or empty (white)
    Image alpha;   // 1 channel, or empty (opaque)
    Image length;  // 1 channel, or empty (unit length)
    std::vector<std::string> warnings;
};

// Throws fur::Error naming the slot ("/textures/alpha") and the file or
// generator on failure. `presetPath` resolves relative file paths.
Image loadSlot(const TextureSlot& slot, TextureUse use, const std::string& presetPath,
               const std::string& slotName, std::vector<std::string>* warnings = nullptr,
               int maxSize = 16384);
MaterialTextures loadMaterialTextures(const TextureSettings& textures, const std::string& presetPath,
                                      int maxSize = 16384);

// Keeps what loadSlot made, so a procedural texture is generated again only
// when its parameters change and a file is read again only when its path,
// size or modification time changes (a slider elsewhere in the preset costs
// nothing). Not thread-safe.
class TextureCache {
public:
    Image load(const TextureSlot& slot, TextureUse use, const std::string& presetPath,
               const std::string& slotName, std::vector<std::string>* warnings = nullptr,
               int maxSize = 16384);
    MaterialTextures loadMaterial(const TextureSettings& textures, const std::string& presetPath,
                                  int maxSize = 16384);
    int misses() const { return m_misses; } // how many loads did real work
    void clear() { m_entries.clear(); }

private:
    struct Entry {
        Image image;
        std::vector<std::string> warnings;
    };
    std::map<std::string, Entry> m_entries;
    int m_misses = 0;
};

} // namespace fur
