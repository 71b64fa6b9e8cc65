#include "render/packed_shell_texels.hpp"

#include <algorithm>
#include <cmath>

namespace fur {

namespace {

// Every alpha uploads as 255 (gpu_texture.cpp rounds k/255 to the nearest).
bool opaque(const Image& image)
{
    if (image.channels < 4)
        return true; // GL reads alpha 1
    for (std::size_t i = 3; i < image.pixels.size(); i += std::size_t(image.channels))
        if (std::lround(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255.0f) != 255)
            return false;
    return true;
}

} // namespace

std::optional<Image> packDiffuseAndMask(const Image& diffuse, const Image& mask)
{
    if (diffuse.empty() || mask.empty() || diffuse.highDynamicRange || mask.highDynamicRange)
        return std::nullopt;
    if (diffuse.width != mask.width || diffuse.height != mask.height || !opaque(diffuse))
        return std::nullopt;
    Image packed(diffuse.width, diffuse.height, 4);
    for (int y = 0; y < diffuse.height; ++y)
        for (int x = 0; x < diffuse.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                // As GL reads the upload: grey for one channel, zero past the image's own.
                const int from = diffuse.channels == 1 ? 0 : c;
                packed.at(x, y, c) = from < diffuse.channels ? diffuse.at(x, y, from) : 0.0f;
            }
            packed.at(x, y, 3) = mask.at(x, y, 0);
        }
    return packed;
}

} // namespace fur
