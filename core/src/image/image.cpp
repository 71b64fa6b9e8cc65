#include <fur/image/image.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace fur {

namespace {

// Dividing the integer level (not multiplying by 1/255) gives the same float a
// uint8 -> float conversion of level k gives, so "exact k/255" holds bit for
// bit; a table keeps the division out of a loop over every texel.
const std::array<float, 256>& levels()
{
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int k = 0; k < 256; ++k)
            t[std::size_t(k)] = float(k) / 255.0f;
        return t;
    }();
    return table;
}

// The Bayer index of (x, y) in 0..63, as shaders/dither.frag builds it.
int bayer8(int x, int y)
{
    x &= 7;
    y &= 7;
    const int xy = x ^ y;
    return ((xy & 1) << 5) | ((x & 1) << 4) | ((xy & 2) << 2) | ((x & 2) << 1) | ((xy & 4) >> 1) |
           ((x & 4) >> 2);
}

} // namespace

void ditherTo8Bit(Image& image)
{
    const std::array<float, 256>& table = levels();
    for (int y = 0; y < image.height; ++y) {
        const int glRow = image.height - 1 - y; // the image is top row first
        for (int x = 0; x < image.width; ++x) {
            const float threshold = (float(bayer8(x, glRow)) + 0.5f) / 64.0f;
            for (int c = 0; c < image.channels; ++c) {
                float& value = image.at(x, y, c);
                const float clamped = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f; // NaN -> 0
                value = table[std::size_t(std::min(255.0f, std::floor(clamped * 255.0f + threshold)))];
            }
        }
    }
    image.highDynamicRange = false;
}

void quantizeTo8Bit(Image& image)
{
    const std::array<float, 256>& table = levels();
    for (float& value : image.pixels) {
        // NaN fails both comparisons and so lands on 0 rather than poisoning an 8-bit upload.
        const float clamped = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f;
        value = table[std::size_t(clamped * 255.0f + 0.5f)]; // truncation is floor here: >= 0
    }
    image.highDynamicRange = false;
}

Image keepChannels(const Image& image, int channels)
{
    Image out(image.width, image.height, channels);
    out.highDynamicRange = image.highDynamicRange;
    const int kept = std::min(channels, image.channels);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < kept; ++c)
                out.at(x, y, c) = image.at(x, y, c);
    return out;
}

Image channelAsGrey(const Image& image, int channel)
{
    if (image.empty() || channel < 0 || channel >= image.channels)
        return image.empty() ? Image() : keepChannels(image, 1);
    Image out(image.width, image.height, 1);
    out.highDynamicRange = image.highDynamicRange;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            out.at(x, y) = image.at(x, y, channel);
    return out;
}

Image redGreenAsRgb(const Image& image)
{
    return image.channels == 2 ? keepChannels(image, 3) : image;
}

} // namespace fur
