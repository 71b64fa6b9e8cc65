#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/base_colours.hpp>

#include <algorithm>
#include <optional>

namespace fur {

std::vector<char> baseColoursInUse(const Mesh& mesh, const Preset& preset,
                                   const std::vector<std::uint32_t>& bareParts)
{
    std::vector<char> inUse(mesh.materials.size(), 0);
    const bool underFur = preset.textures.diffuse.kind == TextureSlot::Kind::Mesh;
    for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
        const int material = mesh.parts[p].material;
        if (material < 0 || std::size_t(material) >= inUse.size())
            continue;
        const bool bare = std::binary_search(bareParts.begin(), bareParts.end(), std::uint32_t(p));
        if (bare || underFur)
            inUse[std::size_t(material)] = 1;
    }
    return inUse;
}

Image baseColourTexel(const MeshMaterial& material)
{
    Image texel(1, 1, 4);
    for (int c = 0; c < 4; ++c)
        texel.pixels[std::size_t(c)] = float(material.baseColour[c]);
    quantizeTo8Bit(texel);
    return texel;
}

Image tintedBaseColour(const Image& decoded, const MeshMaterial& material)
{
    Image tinted = decoded;
    for (std::size_t i = 0; i < tinted.pixels.size(); ++i)
        tinted.pixels[i] = float(double(tinted.pixels[i]) * material.baseColour[int(i % 4)]);
    if (!tinted.highDynamicRange)
        quantizeTo8Bit(tinted);
    return tinted;
}

LoadedImage loadMeshImage(const MeshImage& image, int maxSize)
{
    if (!image.path.empty())
        return loadDiffuseMap(image.path, maxSize);
    if (!image.bytes)
        throw Error::at(image.label, "", "the image has neither a file nor bytes");
    return loadDiffuseMapFromMemory(*image.bytes, image.label, maxSize);
}

std::vector<Image> baseColours(const Mesh& mesh, const std::vector<char>& inUse,
                               const std::function<Image(const MeshImage&)>& decode)
{
    std::vector<Image> colours;
    for (std::size_t m = 0; m < mesh.materials.size(); ++m) {
        const MeshMaterial& material = mesh.materials[m];
        const int image = material.baseColourImage;
        if (image < 0 || m >= inUse.size() || !inUse[m])
            colours.push_back(baseColourTexel(material));
        else
            colours.push_back(tintedBaseColour(decode(mesh.images[std::size_t(image)]), material));
    }
    return colours;
}

std::vector<Image> loadBaseColours(const Mesh& mesh, const std::vector<char>& inUse, int maxSize,
                                   std::vector<std::string>* warnings)
{
    // Each image decoded once, however many materials share it.
    std::vector<std::optional<Image>> decoded(mesh.images.size());
    return baseColours(mesh, inUse, [&](const MeshImage& image) {
        std::optional<Image>& kept = decoded[std::size_t(&image - mesh.images.data())];
        if (!kept) {
            LoadedImage loaded = loadMeshImage(image, maxSize);
            if (warnings)
                warnings->insert(warnings->end(), loaded.warnings.begin(), loaded.warnings.end());
            kept = std::move(loaded.image);
        }
        return *kept;
    });
}

} // namespace fur
