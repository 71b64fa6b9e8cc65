#pragma once
// Keeps what loadSlot made, so a procedural texture is generated again only
// when its parameters change and a file is read again only when its path,
// size or modification time changes (a slider elsewhere in the preset costs
// nothing). Bounded: the least recently used images are dropped once the
// cache holds more than its byte limit, so a long editing session that
// tries a thousand seeds does not keep a thousand textures. Images whose
// values are all exact k/255 (not highDynamicRange: 8-bit files, quantized
// generators) are kept in 8 bits, a quarter of their float size. Not
// thread-safe.

#include <fur/material/material_textures.hpp>
#include <fur/mesh/mesh.hpp>

#include <cstddef>
#include <cstdint>
#include <list>
#include <string>
#include <unordered_map>
#include <vector>

namespace fur {

class TextureCache {
public:
    // 256 MiB: a 4096² RGBA float texture, or sixteen 2048² ones in 8 bits.
    static constexpr std::size_t kDefaultByteLimit = std::size_t(256) << 20;

    explicit TextureCache(std::size_t byteLimit = kDefaultByteLimit) : m_byteLimit(byteLimit) {}

    Image load(const TextureSlot& slot, TextureUse use, const std::string& presetPath,
               const std::string& slotName, std::vector<std::string>* warnings = nullptr,
               int maxSize = 16384);
    MaterialTextures loadMaterial(const TextureSettings& textures, const std::string& presetPath,
                                  int maxSize = 16384);
    // A mesh's base colours as fur::loadBaseColours makes them
    // (fur/material/base_colours.hpp), each texture decoded once while its
    // file or bytes stay the same.
    std::vector<Image> loadBaseColours(const Mesh& mesh, const std::vector<char>& inUse, int maxSize = 16384,
                                       std::vector<std::string>* warnings = nullptr);

    int misses() const { return m_misses; }       // how many loads did real work
    std::size_t bytes() const { return m_bytes; } // what the kept images take
    std::size_t byteLimit() const { return m_byteLimit; }
    std::size_t size() const { return m_entries.size(); }
    void clear();

private:
    // An image as kept: float values, or bytes k standing for k/255.
    struct Stored {
        int width = 0;
        int height = 0;
        int channels = 0;
        bool highDynamicRange = false;
        std::vector<float> floats;
        std::vector<std::uint8_t> bytes;

        static Stored from(const Image& image);
        Image image() const;
        std::size_t byteSize() const { return floats.size() * sizeof(float) + bytes.size(); }
    };
    struct Entry {
        Stored stored;
        std::vector<std::string> warnings;
        std::list<std::string>::iterator recent; // its place in m_recent
    };

    // The image under `key`, made by make(warnings) when not kept.
    template <class Make>
    Image cached(const std::string& key, std::vector<std::string>* warnings, Make&& make);
    void evictBeyondLimit(const std::string& keep);

    std::unordered_map<std::string, Entry> m_entries;
    std::list<std::string> m_recent; // keys, most recently used first
    std::size_t m_byteLimit;
    std::size_t m_bytes = 0;
    int m_misses = 0;
};

} // namespace fur
