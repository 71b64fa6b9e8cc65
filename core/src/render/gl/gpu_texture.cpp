#include "gpu_texture.hpp"

#include <fur/base/error.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace fur::gl {

namespace {

GLenum formatFor(int channels)
{
    switch (channels) {
    case 1:
        return GL_RED;
    case 2:
        return GL_RG;
    case 3:
        return GL_RGB;
    default:
        return GL_RGBA;
    }
}

GLenum internalFormatFor(int channels, bool hdr)
{
    switch (channels) {
    case 1:
        return hdr ? GL_R32F : GL_R8;
    case 2:
        return hdr ? GL_RG32F : GL_RG8;
    case 3:
        return hdr ? GL_RGB32F : GL_RGB8;
    default:
        return hdr ? GL_RGBA32F : GL_RGBA8;
    }
}

// The original demo's sampling: REPEAT both ways, linear magnification,
// and minification with or without mipmaps (made here when asked).
void setDemoSampling(const Texture& texture, bool mipmaps)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    setMipmapped(texture, mipmaps);
}

} // namespace

void setMipmapped(const Texture& texture, bool mipmaps)
{
    glBindTexture(GL_TEXTURE_2D, texture.id());
    if (mipmaps)
        glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
}

void updateTextureRegion(const Texture& texture, const Image& image, int x, int y, int width, int height,
                         bool mipmaps)
{
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, image.width);
    const float* first = image.pixels.data() + image.index(x, y);
    glTexSubImage2D(GL_TEXTURE_2D, 0, x, y, width, height, formatFor(image.channels), GL_FLOAT, first);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (mipmaps)
        glGenerateMipmap(GL_TEXTURE_2D);
}

Texture uploadVolume(const std::uint8_t* texels, int width, int height, int depth)
{
    Texture texture = createTexture();
    glBindTexture(GL_TEXTURE_3D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_R8, width, height, depth, 0, GL_RED, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    return texture;
}

Texture srgbCopy(const Texture& source, bool mipmaps)
{
    glBindTexture(GL_TEXTURE_2D, source.id());
    GLint format = 0, width = 0, height = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &height);
    if (format != GL_R8 && format != GL_RG8 && format != GL_RGB8 && format != GL_RGBA8)
        return {};
    GLint swizzle[4] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    // Read back as RGBA (a 1- or 2-channel texture gives 0 and 1 for the
    // rest, as it reads before its swizzle); the bytes go in unchanged.
    std::vector<std::uint8_t> bytes(std::size_t(width) * std::size_t(height) * 4);
    // (Under gl::StateGuard: no pack buffer bound, no rows skipped; it
    // restores the host's pack state.)
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    Texture copy = createTexture();
    glBindTexture(GL_TEXTURE_2D, copy.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 bytes.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    setDemoSampling(copy, mipmaps);
    return copy;
}

Texture uploadTexture(const Image& image, bool mipmaps, const float fallback[4])
{
    Texture texture = createTexture();
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (image.empty()) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, fallback);
    } else {
        if (image.width > maxSize || image.height > maxSize)
            throw Error::at("texture upload",
                            std::to_string(image.width) + "x" + std::to_string(image.height),
                            "larger than this GL's limit of " + std::to_string(maxSize));
        const GLenum format = formatFor(image.channels);
        // Rows go in as stored, the top row first at v = 0: what WebGL does
        // without UNPACK_FLIP_Y, and glTF's UV convention.
        if (image.highDynamicRange) {
            glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormatFor(image.channels, true)), image.width,
                         image.height, 0, format, GL_FLOAT, image.pixels.data());
        } else {
            std::vector<std::uint8_t> bytes(image.pixels.size());
            for (std::size_t i = 0; i < bytes.size(); ++i) {
                const float v = image.pixels[i];
                bytes[i] = std::uint8_t(std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255.0f));
            }
            glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormatFor(image.channels, false)), image.width,
                         image.height, 0, format, GL_UNSIGNED_BYTE, bytes.data());
        }
        if (image.channels == 1) {
            // A mask reads as grey everywhere (r = g = b), alpha 1.
            const GLint swizzle[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
            glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
        }
    }
    setDemoSampling(texture, mipmaps);
    return texture;
}

} // namespace fur::gl
