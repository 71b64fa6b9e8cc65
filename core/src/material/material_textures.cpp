#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/preset/preset_io.hpp>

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
    case TextureSlot::Kind::Mesh: // the mesh's base colours (base_colours.hpp), not an image of the preset's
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
