#pragma once
// Image → GL texture: linear filtering, REPEAT wrap (the original demo),
// optional mipmaps; 8-bit storage when the values are exact k/255, float
// storage for high-dynamic-range images.

#include "gl_handle.hpp"

#include <fur/image/image.hpp>

#include <cstdint>

namespace fur::gl {

// `fallback` is the colour of the 1x1 texture used for an empty image.
Texture uploadTexture(const Image& image, bool mipmaps, const float fallback[4]);
// Writes the rectangle [x, x + width) x [y, y + height) of `image` into
// `texture`, which holds an image of its size and channel count (the values
// go as floats; GL stores them in the texture's format), and regenerates
// the mipmaps when `mipmaps`.
void updateTextureRegion(const Texture& texture, const Image& image, int x, int y, int width, int height,
                         bool mipmaps);
// A 3D texture of one 8-bit channel, width x height x depth texels (x
// fastest, then y, then the slice), linear in all three, repeating across
// each slice and clamped from slice to slice.
Texture uploadVolume(const std::uint8_t* texels, int width, int height, int depth);
// Switches filtering of an uploaded texture between mipmapped and not.
void setMipmapped(const Texture& texture, bool mipmaps);
// For linear light (docs/shading.md): the 8-bit texels of `source` (an
// uploadTexture of an image that is not high dynamic range) in an sRGB
// format, so reads decode them before filtering (alpha stays linear), with
// its swizzle, wrap and filtering; mipmaps made anew, of the decoded
// values. An empty texture for a float one (linear already).
Texture srgbCopy(const Texture& source, bool mipmaps);

} // namespace fur::gl
