#pragma once
// The strand mask's averages along straight lines: what the light through
// the fur reads (docs/shading.md, "Light through the fur"). A light's path
// through the fur runs to the side of the shaded point; the coverage it
// meets is the mask's mean along that segment. Made once per mask, for
// kDirections directions over half a turn (a line's mean does not depend
// on which way it is walked) and kLevels lengths, 1, 2, 4, ... 128 texels:
// fur.frag reads one texel of it per light, at the segment's middle, in
// the nearest direction, between the two lengths about the segment's.

#include <fur/image/image.hpp>
#include <fur/preset/preset.hpp>

#include <cstdint>
#include <vector>

namespace fur {

// Heights the shaped coverage is averaged over (midpoints).
constexpr int kCoverageShapeHeights = 16;

struct CoverageLines {
    static constexpr int kDirections = 16;
    static constexpr int kLevels = 8;    // level l: the mean of 2^l taps a texel apart (level 0 the mask)
    static constexpr int kMaxSize = 512; // a larger mask is box-halved to this first (its memory: 128 slices)
    int width = 0;
    int height = 0;
    // Slice direction * kLevels + level, row by row: k/255 as the 8-bit
    // 3D texture stores them. Direction d lies at d pi / kDirections from
    // +u towards +v.
    std::vector<std::uint8_t> texels;
    // How the shaped coverage's mean over the mask changes with height: at
    // the midpoint of each of kCoverageShapeHeights bands, over its mean
    // over all of them (all 1 without a shape, or where nothing is
    // covered). The lines hold the height's mean, so the coverage at height
    // h' is about a line's mean times this at h' (modules/lighting.glsl
    // weighs the climb by it).
    std::vector<float> heightProfile;

    std::uint8_t at(int direction, int level, int x, int y) const
    {
        return texels[((std::size_t(direction) * kLevels + std::size_t(level)) * std::size_t(height) +
                       std::size_t(y)) *
                          std::size_t(width) +
                      std::size_t(x)];
    }
};

// From the mask as the GPU holds it (clamped, rounded to k/255; an empty
// image is one white texel): its red, or with `shape` (shaped strands,
// docs/strand-shape.md) each texel's shaped coverage averaged over the
// fur's height (taper and length variation, from its red and green; the
// curl's and clumps' moves are left out: the lines blur over more than
// them), with its height profile from the same evaluations. Level l + 1 is level l read (bilinear, wrapping
// as the mask repeats) 2^(l - 1) texels either side along the direction, averaged: 2^(l + 1) taps from 2^l.
CoverageLines coverageLines(const Image& mask, const StrandSettings* shape = nullptr);

} // namespace fur
