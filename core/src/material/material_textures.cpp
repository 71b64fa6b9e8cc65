#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/texture/texture_generator.hpp>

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

// A direction map keeps red and green (the tangent-space vector); one
// channel has no direction in it.
Image directionChannels(Image image)
{
    if (image.channels < 2)
        throw Error("a direction map needs two channels (red along the tangent, green along the bitangent), "
                    "the image has " +
                    std::to_string(image.channels));
    return image.channels == 2 ? image : keepChannels(image, 2);
}

Image forUse(Image image, TextureUse use)
{
    switch (use) {
    case TextureUse::Diffuse:
        return convertChannels(std::move(image), 4);
    case TextureUse::Mask:
        return convertChannels(std::move(image), 1);
    case TextureUse::Direction:
        return directionChannels(std::move(image));
    case TextureUse::Strand:
        // The profile and the strand's random values (a pattern's colour as
        // it is; a grey mask stays one channel).
        return image.channels <= 3 && image.channels != 2 ? image : keepChannels(std::move(image), 3);
    }
    return image;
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
            Image image = generateTexture(slot.generator);
            // A mask generator's extra channels are the strand shape's (the
            // strands generator's random values): any other slot reads its
            // profile alone, grey, as before they existed.
            const GeneratorInfo* info = findGenerator(slot.generator.name);
            if (info && info->use == TextureUse::Mask && use != TextureUse::Strand && image.channels > 1)
                image = channelAsGrey(image, 0);
            return forUse(std::move(image), use);
        } catch (const Error& e) {
            throw Error::at(presetPath, slotName, e.what());
        }
    case TextureSlot::Kind::File: {
        const std::string path = resolvePresetRelativePath(slot.file, presetPath);
        try {
            LoadedImage loaded = use == TextureUse::Diffuse ? loadDiffuseMap(path, maxSize)
                                 : use == TextureUse::Mask || use == TextureUse::Strand
                                     ? loadMaskMap(path, slot.channel, maxSize)
                                     : loadImage(path, maxSize);
            if (use == TextureUse::Direction)
                loaded.image = directionChannels(std::move(loaded.image));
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
    m.alpha =
        loadSlot(textures.alpha, TextureUse::Strand, presetPath, "/textures/alpha", &m.warnings, maxSize);
    m.length =
        loadSlot(textures.length, TextureUse::Mask, presetPath, "/textures/length", &m.warnings, maxSize);
    m.direction = loadSlot(textures.direction, TextureUse::Direction, presetPath, "/textures/direction",
                           &m.warnings, maxSize);
    return m;
}

} // namespace fur
