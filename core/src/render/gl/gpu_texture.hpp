#pragma once
// Image → GL texture: linear filtering, REPEAT wrap (the original demo),
// optional mipmaps; 8-bit storage when the values are exact k/255, float
// storage for high-dynamic-range images.

#include "gl_handle.hpp"

#include <fur/image/image.hpp>

namespace fur::gl {

// `fallback` is the colour of the 1x1 texture used for an empty image.
Texture uploadTexture(const Image& image, bool mipmaps, const float fallback[4]);
// Switches filtering of an uploaded texture between mipmapped and not.
void setMipmapped(const Texture& texture, bool mipmaps);

} // namespace fur::gl
