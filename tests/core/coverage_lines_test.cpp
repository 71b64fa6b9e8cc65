// The mask's line means for the light through the fur
// (core/src/render/coverage_lines.hpp), worked out by hand on masks whose
// means are known: a constant, stripes across and along a direction.

#include "render/coverage_lines.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Lines = fur::CoverageLines;

// Stripes across u of period 4 (two texels 1, two 0), constant along v.
fur::Image stripes(int size)
{
    fur::Image mask(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            mask.at(x, y) = (x % 4) < 2 ? 1.0f : 0.0f;
    return mask;
}

} // namespace

TEST(CoverageLines, AConstantMaskIsItsOwnMeanAlongEveryLine)
{
    fur::Image mask(16, 8, 1);
    for (float& v : mask.pixels)
        v = 100.0f / 255.0f;
    const Lines lines = fur::coverageLines(mask);
    ASSERT_EQ(lines.width, 16);
    ASSERT_EQ(lines.height, 8);
    ASSERT_EQ(lines.texels.size(), std::size_t(16 * 8 * Lines::kDirections * Lines::kLevels));
    for (std::uint8_t t : lines.texels)
        ASSERT_EQ(t, 100);
    // An empty slot is one white texel: every line covered.
    const Lines white = fur::coverageLines(fur::Image{});
    ASSERT_EQ(white.width, 1);
    for (std::uint8_t t : white.texels)
        ASSERT_EQ(t, 255);
}

TEST(CoverageLines, StripesAreThemselvesAlongThemAndHalfCoveredAcross)
{
    const Lines lines = fur::coverageLines(stripes(16));
    // Along v (direction kDirections / 2, a quarter turn): every tap reads
    // the same stripe, at every length.
    const int alongV = Lines::kDirections / 2;
    for (int level = 0; level < Lines::kLevels; ++level)
        for (int x = 0; x < 16; ++x)
            EXPECT_EQ(lines.at(alongV, level, x, 5), (x % 4) < 2 ? 255 : 0) << level << " " << x;
    // Across (direction 0, along u): level 0 is the mask; level 1 two taps
    // on the texel edges either side, each the two texels' mean, so the
    // texel and its neighbours weigh 1/4, 1/2, 1/4: at x = 0 (neighbours 0
    // and 1) 3/4. From 4 taps on, weights 1, 2, 2, 2, 1 over 5 texels of a
    // period-4 pattern: each phase 2/8, one half.
    EXPECT_EQ(lines.at(0, 0, 0, 3), 255);
    EXPECT_EQ(lines.at(0, 0, 2, 3), 0);
    EXPECT_EQ(lines.at(0, 1, 0, 3), 191); // 0.75 x 255 = 191.25
    EXPECT_EQ(lines.at(0, 1, 1, 3), 191);
    EXPECT_EQ(lines.at(0, 1, 2, 3), 64); // 0.25
    for (int level = 2; level < Lines::kLevels; ++level)
        for (int x = 0; x < 16; ++x)
            EXPECT_NEAR(lines.at(0, level, x, 7), 128, 1) << level << " " << x; // 127.5
}

TEST(CoverageLines, ALargeMaskIsHalvedToTheSizeKept)
{
    const Lines lines = fur::coverageLines(stripes(1024));
    EXPECT_EQ(lines.width, Lines::kMaxSize);
    EXPECT_EQ(lines.height, Lines::kMaxSize);
    // Halved once, the period-4 stripes are period 2 (1, 0): along v still themselves.
    EXPECT_EQ(lines.at(Lines::kDirections / 2, 3, 0, 0), 255);
    EXPECT_EQ(lines.at(Lines::kDirections / 2, 3, 1, 0), 0);
}

TEST(CoverageLines, AShapedStrandIsItsCoverageOverTheFursHeight)
{
    // Every texel's strand ends at 1 - 0.5 x its green (1): covered below
    // h = 0.5, so over the 16 heights half of them: 127.5 -> 128.
    fur::Image mask(8, 8, 2);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            mask.at(x, y, 0) = 1.0f;
            mask.at(x, y, 1) = 1.0f;
        }
    fur::StrandSettings shape;
    shape.lengthVariation = 0.5;
    const Lines lines = fur::coverageLines(mask, &shape);
    for (std::uint8_t t : lines.texels)
        ASSERT_EQ(t, 128);
    // Its height profile: 2 where covered, 0 above (the mean is 1/2).
    const std::vector<float> profile = fur::coverageLines(mask, &shape).heightProfile;
    ASSERT_EQ(profile.size(), std::size_t(fur::kCoverageShapeHeights));
    for (int k = 0; k < fur::kCoverageShapeHeights; ++k)
        EXPECT_FLOAT_EQ(profile[std::size_t(k)], k < fur::kCoverageShapeHeights / 2 ? 2.0f : 0.0f) << k;
}

TEST(CoverageLines, ClumpsThinTheCoverageAsTheirSqueezeSquared)
{
    // Clumping 0.5: at height h a clump covers (1 - 0.5 h)^2 of its cell;
    // the profile is that over its mean over the 16 heights, by hand.
    fur::Image mask(4, 4, 1);
    for (float& v : mask.pixels)
        v = 1.0f;
    fur::StrandSettings shape;
    shape.clumping = 0.5;
    const std::vector<float> profile = fur::coverageLines(mask, &shape).heightProfile;
    double mean = 0.0;
    for (int k = 0; k < 16; ++k)
        mean += std::pow(1.0 - 0.5 * (k + 0.5) / 16.0, 2.0) / 16.0;
    for (int k = 0; k < 16; ++k)
        EXPECT_NEAR(profile[std::size_t(k)], std::pow(1.0 - 0.5 * (k + 0.5) / 16.0, 2.0) / mean, 1e-5) << k;
    // Unshaped: 1 at every height.
    for (float v : fur::coverageLines(mask, nullptr).heightProfile)
        EXPECT_EQ(v, 1.0f);
}
