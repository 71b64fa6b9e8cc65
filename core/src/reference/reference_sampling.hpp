#pragma once
// Texture sampling for the CPU reference renderer, matching what the GPU
// renderer's textures do (gl/gpu_texture.cpp): the same channel expansion
// and 8-bit rounding at upload, bilinear filtering with REPEAT at level 0.

#include <fur/image/image.hpp>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace fur::reference {

class Texture {
public:
    // The image as the GPU holds it after upload: 1 channel reads (r, r, r, 1)
    // (the mask swizzle), 2 channels (r, g, 0, 1), 3 channels (r, g, b, 1);
    // images that are not high dynamic range are clamped and rounded to k/255
    // as the RGBA8 upload does; an empty image is one white texel. With
    // `decodeSrgb` (a lit frame's colour texture, read from an sRGB copy)
    // an 8-bit image's RGB is then decoded from sRGB (reference_colour.hpp),
    // before any filtering; alpha and a high dynamic range image as they are.
    explicit Texture(const Image& image, bool decodeSrgb = false);

    int width() const { return m_width; }
    int height() const { return m_height; }
    // Row y is the image's row y (top row first), which sits at v = 0.
    const glm::dvec4& texel(int x, int y) const { return m_texels[std::size_t(y) * m_width + x]; }

    // GL_LINEAR with GL_REPEAT on both axes: texel centres at (i + 0.5) / size.
    glm::dvec4 sample(const glm::dvec2& uv) const;

private:
    int m_width = 1;
    int m_height = 1;
    std::vector<glm::dvec4> m_texels;
};

// A texture with a chain of levels, read as GL_LINEAR_MIPMAP_LINEAR with
// GL_REPEAT reads it (only the prefiltered shells' layers and their
// sources are read this way: the reference models no other mipmaps).
class MipmappedTexture {
public:
    // Level i + 1 half the size of level i (at least 1), down to 1 x 1.
    explicit MipmappedTexture(std::vector<Texture> levels);
    // The image as uploaded, and below it each level the 2 x 2 mean of the
    // one above (an odd size repeats its last column or row), stored as
    // an 8-bit level stores it unless the image is high dynamic range:
    // what glGenerateMipmap makes of it.
    static MipmappedTexture boxFiltered(const Image& image);

    int levelCount() const { return int(m_levels.size()); }
    const Texture& level(int i) const { return m_levels[std::size_t(i)]; }
    // At `lod` <= 0 level 0 bilinear (magnification), else the two levels
    // about it (clamped to the last) bilinear, blended by its fraction.
    glm::dvec4 sample(const glm::dvec2& uv, double lod) const;

private:
    std::vector<Texture> m_levels;
};

} // namespace fur::reference
