#pragma once
// A 5x7 bitmap font for ASCII 32..126, so that plots can carry text without a
// font file or library.

#include <array>
#include <cstdint>

namespace furcli {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;

// One row per entry, top row first; bit 4 is the leftmost column. Characters
// outside 32..126 come back as '?' so that unexpected text stays visible.
const std::array<std::uint8_t, kGlyphHeight>& glyphRows(char c);

} // namespace furcli
