#pragma once
// A shell's two reads as one (plain, lit and grouped shells): the diffuse's
// RGB with the strand mask's red in alpha, one RGBA texture read where a
// shell would read two.
// Exact where it applies: an 8-bit opaque diffuse (every alpha 1, or fewer
// than four channels) of the mask's size, both 8-bit. Bilinear, trilinear
// and mipmap filtering work per channel over the same texel grid, so each
// channel reads what its own texture would have given (fur.frag's
// FUR_PACKED_MASK; tests/gl/packed_texels_test.cpp compares the pixels).

#include <fur/image/image.hpp>

#include <optional>

namespace fur {

// The packed image, or nothing where packing would change a read: either
// image empty or high-dynamic-range, sizes that differ, or a diffuse alpha
// below 1 somewhere (the shell's alpha is diffuse alpha x mask, and a
// filtered product is not the product of the filtered values).
// The RGB are what GL reads from the diffuse as uploaded: a one-channel
// image grey (r = g = b), a two-channel one (r, g, 0).
std::optional<Image> packDiffuseAndMask(const Image& diffuse, const Image& mask);

} // namespace fur
