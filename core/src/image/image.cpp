#include <fur/image/image.hpp>

#include <array>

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

} // namespace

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

} // namespace fur
