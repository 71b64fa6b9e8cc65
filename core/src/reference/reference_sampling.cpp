#include "reference/reference_sampling.hpp"

#include "reference/reference_colour.hpp"

#include <algorithm>
#include <cmath>

namespace fur::reference {

namespace {

// The byte gpu_texture.cpp uploads for an 8-bit image, computed in float
// the same way so both sides see the same k/255.
double uploadedByte(float v)
{
    return double(std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255.0f)) / 255.0;
}

// Texel index i wrapped into [0, n) for any integer-valued double, including
// negative ones and ones far outside int range (large UV tiling).
int wrapIndex(double i, int n)
{
    const double m = i - double(n) * std::floor(i / double(n));
    return std::clamp(int(m), 0, n - 1); // the clamp catches m rounding up to n
}

} // namespace

Texture::Texture(const Image& image, bool decodeSrgb)
{
    if (image.empty()) {
        m_texels.assign(1, glm::dvec4(1.0));
        return;
    }
    m_width = image.width;
    m_height = image.height;
    m_texels.resize(std::size_t(m_width) * m_height);
    const int channels = std::min(image.channels, 4);
    for (int y = 0; y < m_height; ++y) {
        for (int x = 0; x < m_width; ++x) {
            double v[4] = {0.0, 0.0, 0.0, 1.0};
            for (int c = 0; c < channels; ++c) {
                const float f = image.at(x, y, c);
                v[c] = image.highDynamicRange ? double(f) : uploadedByte(f);
            }
            if (channels == 1)
                v[1] = v[2] = v[0];
            if (decodeSrgb && !image.highDynamicRange)
                for (int c = 0; c < 3; ++c)
                    v[c] = decodedSrgb(v[c]);
            m_texels[std::size_t(y) * m_width + x] = glm::dvec4(v[0], v[1], v[2], v[3]);
        }
    }
}

glm::dvec4 Texture::sample(const glm::dvec2& uv) const
{
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y))
        return texel(0, 0); // the GPU's answer is undefined; any finite one will do
    const double x = uv.x * m_width - 0.5;
    const double y = uv.y * m_height - 0.5;
    const double x0 = std::floor(x);
    const double y0 = std::floor(y);
    const double fx = x - x0;
    const double fy = y - y0;
    const int ix0 = wrapIndex(x0, m_width);
    const int ix1 = wrapIndex(x0 + 1.0, m_width);
    const int iy0 = wrapIndex(y0, m_height);
    const int iy1 = wrapIndex(y0 + 1.0, m_height);
    const glm::dvec4 row0 = texel(ix0, iy0) * (1.0 - fx) + texel(ix1, iy0) * fx;
    const glm::dvec4 row1 = texel(ix0, iy1) * (1.0 - fx) + texel(ix1, iy1) * fx;
    return row0 * (1.0 - fy) + row1 * fy;
}

MipmappedTexture::MipmappedTexture(std::vector<Texture> levels) : m_levels(std::move(levels))
{
    if (m_levels.empty())
        m_levels.emplace_back(Image{});
}

MipmappedTexture MipmappedTexture::boxFiltered(const Image& image)
{
    std::vector<Texture> levels;
    levels.emplace_back(image);
    while (levels.back().width() > 1 || levels.back().height() > 1) {
        const Texture& above = levels.back();
        const int w = std::max(above.width() / 2, 1), h = std::max(above.height() / 2, 1);
        Image level(w, h, 4);
        level.highDynamicRange = image.highDynamicRange;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                glm::dvec4 sum(0.0);
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx)
                        sum += above.texel(std::min(2 * x + dx, above.width() - 1),
                                           std::min(2 * y + dy, above.height() - 1));
                for (int c = 0; c < 4; ++c)
                    level.at(x, y, c) = float(sum[c] * 0.25);
            }
        levels.emplace_back(level);
    }
    return MipmappedTexture(std::move(levels));
}

glm::dvec4 MipmappedTexture::sample(const glm::dvec2& uv, double lod) const
{
    if (!(lod > 0.0)) // also NaN
        return m_levels.front().sample(uv);
    const int last = levelCount() - 1;
    const double d = std::min(lod, double(last));
    const int lower = int(std::floor(d));
    if (lower >= last)
        return m_levels.back().sample(uv);
    const double t = d - lower;
    return m_levels[std::size_t(lower)].sample(uv) * (1.0 - t) +
           m_levels[std::size_t(lower + 1)].sample(uv) * t;
}

} // namespace fur::reference
