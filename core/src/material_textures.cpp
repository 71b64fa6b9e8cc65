#include <fur/error.hpp>
#include <fur/image_io.hpp>
#include <fur/material_textures.hpp>
#include <fur/preset_io.hpp>

#include <cstdio>
#include <filesystem>

namespace fur {

namespace {

// A mask generator may fill a diffuse slot (grey) and a pattern a mask slot
// (its red channel, as the demo reads .r).
Image convertChannels(Image image, int channels)
{
    if (image.channels == channels)
        return image;
    Image out(image.width, image.height, channels);
    out.highDynamicRange = image.highDynamicRange;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < channels; ++c)
                out.at(x, y, c) =
                    channels == 4 && c == 3 ? 1.0f : image.at(x, y, image.channels == 1 ? 0 : c);
    return out;
}

} // namespace

Image loadSlot(const TextureSlot& slot, TextureUse use, const std::string& presetPath,
               const std::string& slotName, std::vector<std::string>* warnings, int maxSize)
{
    switch (slot.kind) {
    case TextureSlot::Kind::None:
        return {};
    case TextureSlot::Kind::Generator:
        try {
            return convertChannels(generateTexture(slot.generator), use == TextureUse::Diffuse ? 4 : 1);
        } catch (const Error& e) {
            throw Error::at(presetPath, slotName, e.what());
        }
    case TextureSlot::Kind::File: {
        const std::string path = resolvePresetRelativePath(slot.file, presetPath);
        try {
            LoadedImage loaded = use == TextureUse::Diffuse ? loadDiffuseMap(path, maxSize)
                                                            : loadMaskMap(path, slot.channel, maxSize);
            if (warnings)
                for (const std::string& w : loaded.warnings)
                    warnings->push_back(slotName + ": " + w);
            return std::move(loaded.image);
        } catch (const Error& e) {
            throw Error::at(presetPath, slotName, e.what());
        }
    }
    }
    return {};
}

MaterialTextures loadMaterialTextures(const TextureSettings& textures, const std::string& presetPath,
                                      int maxSize)
{
    MaterialTextures m;
    m.diffuse = loadSlot(textures.diffuse, TextureUse::Diffuse, presetPath, "/textures/diffuse", &m.warnings,
                         maxSize);
    m.alpha = loadSlot(textures.alpha, TextureUse::Mask, presetPath, "/textures/alpha", &m.warnings, maxSize);
    m.length =
        loadSlot(textures.length, TextureUse::Mask, presetPath, "/textures/length", &m.warnings, maxSize);
    return m;
}

} // namespace fur

namespace fur {

namespace {

std::string exact(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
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
        const std::string path = resolvePresetRelativePath(slot.file, presetPath);
        std::error_code ec;
        const auto time = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
        const auto size = std::filesystem::file_size(path, ec);
        key += "file|" + path + "|" + std::to_string(int(slot.channel)) + "|" + std::to_string(time) + "|" +
               std::to_string(ec ? 0 : size);
    } else {
        key += "none";
    }
    return key;
}

} // namespace

Image TextureCache::load(const TextureSlot& slot, TextureUse use, const std::string& presetPath,
                         const std::string& slotName, std::vector<std::string>* warnings, int maxSize)
{
    // The slot name is part of the key: the cached warnings carry it.
    const std::string key = slotName + "|" + cacheKey(slot, use, presetPath, maxSize);
    auto it = m_entries.find(key);
    if (it == m_entries.end()) {
        Entry e;
        e.image = loadSlot(slot, use, presetPath, slotName, &e.warnings, maxSize); // throws: nothing cached
        ++m_misses;
        it = m_entries.emplace(key, std::move(e)).first;
    }
    if (warnings)
        warnings->insert(warnings->end(), it->second.warnings.begin(), it->second.warnings.end());
    return it->second.image;
}

MaterialTextures TextureCache::loadMaterial(const TextureSettings& textures, const std::string& presetPath,
                                            int maxSize)
{
    MaterialTextures m;
    m.diffuse =
        load(textures.diffuse, TextureUse::Diffuse, presetPath, "/textures/diffuse", &m.warnings, maxSize);
    m.alpha = load(textures.alpha, TextureUse::Mask, presetPath, "/textures/alpha", &m.warnings, maxSize);
    m.length = load(textures.length, TextureUse::Mask, presetPath, "/textures/length", &m.warnings, maxSize);
    return m;
}

} // namespace fur
