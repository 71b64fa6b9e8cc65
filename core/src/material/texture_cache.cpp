#include <fur/material/base_colours.hpp>
#include <fur/material/texture_cache.hpp>
#include <fur/preset/preset_io.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <xxhash.h>

namespace fur {

namespace {

std::string exact(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

// A file as it is now: its path, modification time and size.
std::string fileKey(const std::string& path)
{
    std::error_code ec;
    const auto time = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
    const auto size = std::filesystem::file_size(path, ec);
    return "file|" + path + "|" + std::to_string(time) + "|" + std::to_string(ec ? 0 : size);
}

// Everything that decides a slot's image, as one string.
std::string cacheKey(const TextureSlot& slot, TextureUse use, const std::string& presetPath, int maxSize)
{
    std::string key = std::to_string(int(use)) + "|" + std::to_string(maxSize) + "|";
    if (slot.kind == TextureSlot::Kind::Generator) {
        const GeneratorSpec& g = slot.generator;
        key += "gen|" + g.name + "|" + std::to_string(g.seed) + "|" + std::to_string(g.size);
        for (const auto& [k, v] : g.numbers)
            key += "|" + k + "=" + exact(v);
        for (const auto& [k, c] : g.colours)
            key += "|" + k + "=" + exact(c[0]) + "," + exact(c[1]) + "," + exact(c[2]);
    } else if (slot.kind == TextureSlot::Kind::File) {
        key += fileKey(resolvePresetRelativePath(slot.file, presetPath)) + "|" +
               std::to_string(int(slot.channel));
    } else {
        key += "none"; // also Kind::Mesh: the slot's own image is empty
    }
    return key;
}

} // namespace

TextureCache::Stored TextureCache::Stored::from(const Image& image)
{
    Stored s;
    s.width = image.width;
    s.height = image.height;
    s.channels = image.channels;
    s.highDynamicRange = image.highDynamicRange;
    if (image.highDynamicRange) {
        s.floats = image.pixels;
        return s;
    }
    // Not highDynamicRange promises every value is an exact k/255 in [0, 1].
    s.bytes.resize(image.pixels.size());
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        s.bytes[i] = std::uint8_t(std::lround(image.pixels[i] * 255.0f));
    return s;
}

Image TextureCache::Stored::image() const
{
    Image image;
    image.width = width;
    image.height = height;
    image.channels = channels;
    image.highDynamicRange = highDynamicRange;
    if (highDynamicRange) {
        image.pixels = floats;
        return image;
    }
    image.pixels.resize(bytes.size());
    for (std::size_t i = 0; i < bytes.size(); ++i)
        image.pixels[i] = float(bytes[i]) / 255.0f;
    return image;
}

void TextureCache::clear()
{
    m_entries.clear();
    m_recent.clear();
    m_bytes = 0;
}

void TextureCache::evictBeyondLimit(const std::string& keep)
{
    // The image just asked for stays even when it alone exceeds the limit.
    while (m_bytes > m_byteLimit && m_recent.size() > 1) {
        const std::string& oldest = m_recent.back();
        if (oldest == keep)
            break;
        const auto it = m_entries.find(oldest);
        m_bytes -= it->second.stored.byteSize();
        m_entries.erase(it);
        m_recent.pop_back();
    }
}

Image TextureCache::load(const TextureSlot& slot, TextureUse use, const std::string& presetPath,
                         const std::string& slotName, std::vector<std::string>* warnings, int maxSize)
{
    // The slot name is part of the key: the cached warnings carry it.
    return cached(slotName + "|" + cacheKey(slot, use, presetPath, maxSize), warnings,
                  [&](std::vector<std::string>& entryWarnings) {
                      return loadSlot(slot, use, presetPath, slotName, &entryWarnings, maxSize);
                  });
}

std::vector<Image> TextureCache::loadBaseColours(const Mesh& mesh, const std::vector<char>& inUse,
                                                 int maxSize, std::vector<std::string>* warnings)
{
    return baseColours(mesh, inUse, [&](const MeshImage& image) {
        // A file by its path, size and time; bytes by their hash.
        std::string key = "mesh image|" + image.label + "|" + std::to_string(maxSize) + "|";
        if (!image.path.empty())
            key += fileKey(image.path);
        else if (image.bytes)
            key += "bytes|" + std::to_string(image.bytes->size()) + "|" +
                   std::to_string(XXH3_64bits(image.bytes->data(), image.bytes->size()));
        return cached(key, warnings, [&](std::vector<std::string>& entryWarnings) {
            LoadedImage loaded = loadMeshImage(image, maxSize);
            entryWarnings = std::move(loaded.warnings);
            return std::move(loaded.image);
        });
    });
}

template <class Make>
Image TextureCache::cached(const std::string& key, std::vector<std::string>* warnings, Make&& make)
{
    auto it = m_entries.find(key);
    if (it != m_entries.end()) {
        m_recent.splice(m_recent.begin(), m_recent, it->second.recent);
    } else {
        Entry e;
        const Image image = make(e.warnings); // throws: nothing kept
        ++m_misses;
        e.stored = Stored::from(image);
        m_bytes += e.stored.byteSize();
        m_recent.push_front(key);
        e.recent = m_recent.begin();
        it = m_entries.emplace(key, std::move(e)).first;
        evictBeyondLimit(key);
    }
    if (warnings)
        warnings->insert(warnings->end(), it->second.warnings.begin(), it->second.warnings.end());
    return it->second.stored.image();
}

MaterialTextures TextureCache::loadMaterial(const TextureSettings& textures, const std::string& presetPath,
                                            int maxSize)
{
    MaterialTextures m;
    m.diffuse =
        load(textures.diffuse, TextureUse::Diffuse, presetPath, "/textures/diffuse", &m.warnings, maxSize);
    m.alpha = load(textures.alpha, TextureUse::Strand, presetPath, "/textures/alpha", &m.warnings, maxSize);
    m.length = load(textures.length, TextureUse::Mask, presetPath, "/textures/length", &m.warnings, maxSize);
    m.direction = load(textures.direction, TextureUse::Direction, presetPath, "/textures/direction",
                       &m.warnings, maxSize);
    return m;
}

} // namespace fur
