// The streaming area-average downscale the image loader shrinks large files
// with: exact block means, the mean kept at any ratio, and the same result
// however the rows arrive in bands.

#include "image/area_downscale.hpp"

#include <fur/base/error.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace {

std::vector<float> ramp(int width, int height, int channels)
{
    std::vector<float> values(std::size_t(width) * height * channels);
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = float((i * 37) % 101) / 100.0f;
    return values;
}

fur::Image downscale(const std::vector<float>& source, int width, int height, int channels, int targetWidth,
                     int targetHeight, int band)
{
    fur::AreaDownscale d(width, height, channels, targetWidth, targetHeight);
    const std::size_t rowValues = std::size_t(width) * channels;
    for (int row = 0; row < height; row += band)
        d.addRows(source.data() + row * rowValues, std::min(band, height - row));
    return d.finish();
}

TEST(AreaDownscale, IntegerRatioGivesBlockMeans)
{
    const int width = 8, height = 6, channels = 2;
    const std::vector<float> source = ramp(width, height, channels);
    const fur::Image target = downscale(source, width, height, channels, 4, 2, 1);
    ASSERT_EQ(target.width, 4);
    ASSERT_EQ(target.height, 2);
    ASSERT_EQ(target.channels, channels);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < channels; ++c) {
                double sum = 0.0;
                for (int sy = 3 * y; sy < 3 * y + 3; ++sy)
                    for (int sx = 2 * x; sx < 2 * x + 2; ++sx)
                        sum += source[(std::size_t(sy) * width + sx) * channels + c];
                EXPECT_NEAR(target.at(x, y, c), sum / 6.0, 1e-6) << x << "," << y << "," << c;
            }
}

TEST(AreaDownscale, SplitsAStraddlingPixelByArea)
{
    // 5 pixels into 3: a target pixel is 5/3 source pixels wide, so source
    // pixel 1 gives 2/3 of itself to target 0 and 1/3 to target 1, and
    // source pixel 3 gives 1/3 to target 1 and 2/3 to target 2.
    const std::vector<float> source = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f};
    const fur::Image target = downscale(source, 5, 1, 1, 3, 1, 1);
    ASSERT_EQ(target.pixels.size(), 3u);
    EXPECT_NEAR(target.pixels[0], (1.0 + 2.0 * (2.0 / 3.0)) / (5.0 / 3.0), 1e-6);
    EXPECT_NEAR(target.pixels[1], (2.0 / 3.0 + 3.0 + 4.0 / 3.0) / (5.0 / 3.0), 1e-6);
    EXPECT_NEAR(target.pixels[2], (4.0 * (2.0 / 3.0) + 5.0) / (5.0 / 3.0), 1e-6);
}

TEST(AreaDownscale, KeepsTheMeanAndTheRangeAtAnyRatio)
{
    const int width = 37, height = 23, channels = 3;
    const std::vector<float> source = ramp(width, height, channels);
    for (const auto& [tw, th] : {std::pair{5, 3}, std::pair{36, 22}, std::pair{1, 1}, std::pair{37, 7}}) {
        const fur::Image target = downscale(source, width, height, channels, tw, th, 4);
        for (int c = 0; c < channels; ++c) {
            double sourceMean = 0.0, targetMean = 0.0;
            float low = 1.0f, high = 0.0f;
            for (std::size_t i = c; i < source.size(); i += channels) {
                sourceMean += source[i] / double(width * height);
                low = std::min(low, source[i]);
                high = std::max(high, source[i]);
            }
            for (std::size_t i = c; i < target.pixels.size(); i += channels) {
                targetMean += target.pixels[i] / double(tw * th);
                EXPECT_GE(target.pixels[i], low - 1e-6f);
                EXPECT_LE(target.pixels[i], high + 1e-6f);
            }
            EXPECT_NEAR(targetMean, sourceMean, 1e-6) << tw << "x" << th << " channel " << c;
        }
    }
}

TEST(AreaDownscale, BandsDoNotChangeTheResult)
{
    const int width = 19, height = 17, channels = 4;
    const std::vector<float> source = ramp(width, height, channels);
    const fur::Image whole = downscale(source, width, height, channels, 7, 5, height);
    for (int band : {1, 2, 3, 16}) {
        const fur::Image banded = downscale(source, width, height, channels, 7, 5, band);
        EXPECT_EQ(banded.pixels, whole.pixels) << "band " << band;
    }
}

TEST(AreaDownscale, RefusesAnUpscaleAndMissingRows)
{
    EXPECT_THROW(fur::AreaDownscale(4, 4, 1, 5, 2), fur::Error);
    EXPECT_THROW(fur::AreaDownscale(4, 4, 1, 2, 0), fur::Error);
    fur::AreaDownscale d(4, 4, 1, 2, 2);
    const std::vector<float> rows(12, 0.5f);
    d.addRows(rows.data(), 3);
    EXPECT_THROW(d.finish(), fur::Error);
    d.addRows(rows.data(), 1);
    EXPECT_THROW(d.addRows(rows.data(), 1), fur::Error);
}

} // namespace
