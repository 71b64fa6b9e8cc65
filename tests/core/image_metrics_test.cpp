// Image metrics: the figures the accuracy tests and `fur bench` judge renders
// by, checked against values worked out by hand.

#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A textured RGBA image (smooth gradients plus a checker), so SSIM has
// structure to compare; values are multiples of 1/64 inside [0.25, 0.75] so
// that offsets by powers of two stay exact.
fur::Image texturedImage(int width = 48, int height = 40)
{
    fur::Image im(width, height, 4);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const int checker = ((x / 4) + (y / 4)) % 2;
            im.at(x, y, 0) = float(16 + (x % 16) + 8 * checker) / 64.0f;
            im.at(x, y, 1) = float(16 + (y % 16) + 4 * checker) / 64.0f;
            im.at(x, y, 2) = float(16 + ((x + y) % 32)) / 64.0f;
            im.at(x, y, 3) = 1.0f;
        }
    }
    return im;
}

// Deterministic noise in [-amplitude, amplitude]: the same on every machine,
// unlike the standard distributions.
fur::Image withNoise(const fur::Image& source, float amplitude)
{
    fur::Image im = source;
    std::uint32_t state = 12345u;
    for (std::size_t i = 0; i < im.pixels.size(); ++i) {
        if (i % 4 == 3)
            continue;
        state = state * 1664525u + 1013904223u;
        const float unit = float(state >> 8) / float(1u << 24); // [0,1)
        im.pixels[i] += amplitude * (2.0f * unit - 1.0f);
    }
    return im;
}

TEST(ImageMetrics, IdenticalImagesHaveNoError)
{
    const fur::Image a = texturedImage();
    const fur::ImageDifference d = fur::compareImages(a, a);
    EXPECT_EQ(d.rmse, 0.0);
    EXPECT_EQ(d.maxAbs, 0.0);
    EXPECT_EQ(d.meanAbs, 0.0);
    EXPECT_TRUE(std::isinf(d.psnr));
    EXPECT_GT(d.psnr, 0.0);
    EXPECT_NEAR(d.ssim, 1.0, 1e-12);
}

TEST(ImageMetrics, ConstantOffsetGivesThatOffsetEverywhere)
{
    const fur::Image a = texturedImage();
    fur::Image b = a;
    const double offset = 0.0625;
    for (std::size_t i = 0; i < b.pixels.size(); ++i)
        if (i % 4 != 3)
            b.pixels[i] += float(offset);
    const fur::ImageDifference d = fur::compareImages(a, b);
    EXPECT_NEAR(d.rmse, offset, 1e-9);
    EXPECT_NEAR(d.maxAbs, offset, 1e-9);
    EXPECT_NEAR(d.meanAbs, offset, 1e-9);
    EXPECT_NEAR(d.psnr, 20.0 * std::log10(1.0 / offset), 1e-6);
    EXPECT_LT(d.ssim, 1.0);
}

TEST(ImageMetrics, NonBinaryOffsetWithinFloatRounding)
{
    const fur::Image a = texturedImage();
    fur::Image b = a;
    for (std::size_t i = 0; i < b.pixels.size(); ++i)
        if (i % 4 != 3)
            b.pixels[i] += 0.01f;
    const fur::ImageDifference d = fur::compareImages(a, b);
    EXPECT_NEAR(d.rmse, 0.01, 1e-6);
    EXPECT_NEAR(d.maxAbs, 0.01, 1e-6);
    EXPECT_NEAR(d.psnr, 40.0, 1e-3);
}

TEST(ImageMetrics, SingleChangedPixel)
{
    fur::Image a(8, 8, 4), b(8, 8, 4);
    for (float& v : a.pixels)
        v = 0.25f;
    b = a;
    b.at(3, 5, 1) = 0.75f; // one green value differs by 0.5
    const fur::ImageDifference d = fur::compareImages(a, b);
    const double values = 8.0 * 8.0 * 3.0;
    EXPECT_NEAR(d.rmse, std::sqrt(0.25 / values), 1e-12);
    EXPECT_NEAR(d.maxAbs, 0.5, 1e-12);
    EXPECT_NEAR(d.meanAbs, 0.5 / values, 1e-12);
    EXPECT_NEAR(d.psnr, 20.0 * std::log10(1.0 / std::sqrt(0.25 / values)), 1e-9);
    EXPECT_LT(d.ssim, 1.0);
}

TEST(ImageMetrics, AlphaIgnoredWithThreeChannelsCountedWithFour)
{
    const fur::Image a = texturedImage();
    fur::Image b = a;
    for (std::size_t i = 3; i < b.pixels.size(); i += 4)
        b.pixels[i] = 0.0f;
    const fur::ImageDifference rgb = fur::compareImages(a, b, 3);
    EXPECT_EQ(rgb.rmse, 0.0);
    EXPECT_TRUE(std::isinf(rgb.psnr));
    EXPECT_NEAR(rgb.ssim, 1.0, 1e-12);

    const fur::ImageDifference rgba = fur::compareImages(a, b, 4);
    EXPECT_NEAR(rgba.rmse, std::sqrt(1.0 / 4.0), 1e-9); // alpha differs by 1 in one value of four
    EXPECT_NEAR(rgba.maxAbs, 1.0, 1e-12);
    EXPECT_NEAR(rgba.meanAbs, 0.25, 1e-9);
}

TEST(ImageMetrics, SsimFallsWithMoreNoise)
{
    const fur::Image a = texturedImage();
    const double little = fur::compareImages(a, withNoise(a, 0.02f)).ssim;
    const double more = fur::compareImages(a, withNoise(a, 0.1f)).ssim;
    const double most = fur::compareImages(a, withNoise(a, 0.3f)).ssim;
    EXPECT_LT(little, 1.0);
    EXPECT_GT(little, 0.5);
    EXPECT_LT(more, little);
    EXPECT_LT(most, more);
    EXPECT_GT(most, -1.0);
}

TEST(ImageMetrics, SsimSeesContrastAndBrightnessChanges)
{
    const fur::Image a = texturedImage();
    fur::Image contrast = a, brightness = a;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        if (i % 4 == 3)
            continue;
        contrast.pixels[i] = 0.5f + 0.5f * (a.pixels[i] - 0.5f);
        brightness.pixels[i] = a.pixels[i] + 0.2f;
    }
    const double contrastSsim = fur::compareImages(a, contrast).ssim;
    const double brightnessSsim = fur::compareImages(a, brightness).ssim;
    EXPECT_LT(contrastSsim, 0.99);
    EXPECT_GT(contrastSsim, 0.0);
    EXPECT_LT(brightnessSsim, 0.99);
    EXPECT_GT(brightnessSsim, 0.0);
}

TEST(ImageMetrics, SsimIsSymmetric)
{
    const fur::Image a = texturedImage();
    const fur::Image b = withNoise(a, 0.1f);
    EXPECT_NEAR(fur::compareImages(a, b).ssim, fur::compareImages(b, a).ssim, 1e-12);
}

TEST(ImageMetrics, SingleChannelMasksCompare)
{
    fur::Image a(16, 16, 1), b(16, 16, 1);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            a.at(x, y) = float((x + y) % 2);
    b = a;
    b.at(0, 0) = 1.0f - b.at(0, 0);
    const fur::ImageDifference d = fur::compareImages(a, b, 1);
    EXPECT_NEAR(d.rmse, std::sqrt(1.0 / 256.0), 1e-12);
    EXPECT_LT(d.ssim, 1.0);
}

TEST(ImageMetrics, SizeMismatchNamesBothSizes)
{
    const fur::Image a(64, 32, 4), b(32, 32, 4);
    try {
        fur::compareImages(a, b);
        FAIL() << "expected fur::Error";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), AllOf(HasSubstr("64x32"), HasSubstr("32x32")));
    }
    EXPECT_THROW(fur::differenceImage(a, b), fur::Error);
}

TEST(ImageMetrics, ChannelMismatchAndBadChannelCountThrow)
{
    EXPECT_THROW(fur::compareImages(fur::Image(8, 8, 4), fur::Image(8, 8, 3)), fur::Error);
    EXPECT_THROW(fur::compareImages(fur::Image(8, 8, 1), fur::Image(8, 8, 1), 3), fur::Error);
    EXPECT_THROW(fur::compareImages(fur::Image(8, 8, 4), fur::Image(8, 8, 4), 0), fur::Error);
    EXPECT_THROW(fur::compareImages(fur::Image(), fur::Image()), fur::Error);
}

TEST(ImageMetrics, DifferenceImageScalesClampsAndSetsAlpha)
{
    fur::Image a(2, 1, 4), b(2, 1, 4);
    a.at(0, 0, 0) = 0.5f;
    b.at(0, 0, 0) = 0.25f; // |d| 0.25
    a.at(0, 0, 1) = 0.1f;
    b.at(0, 0, 1) = 0.2f; // |d| 0.1, sign ignored
    a.at(1, 0, 2) = 1.0f; // |d| 1, clamped after scaling
    a.at(0, 0, 3) = 0.3f; // alpha differences are not shown

    const fur::Image d = fur::differenceImage(a, b, 2.0);
    ASSERT_EQ(d.width, 2);
    ASSERT_EQ(d.height, 1);
    ASSERT_EQ(d.channels, 4);
    EXPECT_NEAR(d.at(0, 0, 0), 0.5f, 1e-6f);
    EXPECT_NEAR(d.at(0, 0, 1), 0.2f, 1e-6f);
    EXPECT_FLOAT_EQ(d.at(0, 0, 2), 0.0f);
    EXPECT_FLOAT_EQ(d.at(0, 0, 3), 1.0f);
    EXPECT_FLOAT_EQ(d.at(1, 0, 2), 1.0f);
    EXPECT_FLOAT_EQ(d.at(1, 0, 3), 1.0f);

    const fur::Image unscaled = fur::differenceImage(a, b);
    EXPECT_NEAR(unscaled.at(0, 0, 0), 0.25f, 1e-6f);
    EXPECT_NEAR(unscaled.at(0, 0, 1), 0.1f, 1e-6f);
}

TEST(ImageMetrics, DifferenceOfMaskIsGrey)
{
    fur::Image a(1, 1, 1), b(1, 1, 1);
    a.at(0, 0) = 0.75f;
    b.at(0, 0) = 0.5f;
    const fur::Image d = fur::differenceImage(a, b);
    ASSERT_EQ(d.channels, 4);
    for (int c = 0; c < 3; ++c)
        EXPECT_FLOAT_EQ(d.at(0, 0, c), 0.25f);
    EXPECT_FLOAT_EQ(d.at(0, 0, 3), 1.0f);
}

} // namespace

TEST(ImageMetrics, SsimOfFlatImagesIsItsClosedForm)
{
    // No variance and no covariance: SSIM = (2 mx my + C1) / (mx^2 + my^2 + C1)
    // = (2 0.2 0.6 + 1e-4) / (0.04 + 0.36 + 1e-4) = 0.60009997500625.
    fur::Image a(9, 7, 1), b(9, 7, 1);
    std::fill(a.pixels.begin(), a.pixels.end(), 0.2f);
    std::fill(b.pixels.begin(), b.pixels.end(), 0.6f);
    // The floats 0.2f and 0.6f are not 0.2 and 0.6: 1e-8 covers them.
    EXPECT_NEAR(fur::compareImages(a, b, 1).ssim, 0.60009997500625, 1e-7);
}

TEST(ImageMetrics, SsimOfAToneCurvedPatternMatchesAnIndependentComputation)
{
    // a = ((3x + 5y) mod 7) / 6 on 12x10, b = 0.25 + 0.5 a^2. Expected value
    // from a separate script that sums the 11x11 Gaussian window (sigma 1.5,
    // edges clamped) directly in 2D instead of in two 1D passes, in double:
    // 0.7804478758891157. The pattern's values k/6 are not floats exactly.
    fur::Image a(12, 10, 1), b(12, 10, 1);
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 12; ++x) {
            const double v = ((3 * x + 5 * y) % 7) / 6.0;
            a.at(x, y) = float(v);
            b.at(x, y) = float(0.25 + 0.5 * v * v);
        }
    }
    EXPECT_NEAR(fur::compareImages(a, b, 1).ssim, 0.7804478758891157, 1e-6);
}
