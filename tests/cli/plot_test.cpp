// The benchmark's time-vs-error plot: properties a picture must have, checked
// without comparing against a stored image.

#include "plot.hpp"
#include "plot_font.hpp"

#include <fur/base/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using furcli::PlotAxes;
using furcli::PlotPoint;
using furcli::PlotSeries;

constexpr std::array<float, 3> kOrange{0.85f, 0.37f, 0.0f};
constexpr std::array<float, 3> kBlue{0.0f, 0.45f, 0.7f};

bool hasColour(const fur::Image& im, const std::array<float, 3>& c, float tolerance = 0.01f)
{
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            if (std::abs(im.at(x, y, 0) - c[0]) < tolerance && std::abs(im.at(x, y, 1) - c[1]) < tolerance &&
                std::abs(im.at(x, y, 2) - c[2]) < tolerance)
                return true;
    return false;
}

std::size_t nonWhitePixels(const fur::Image& im)
{
    std::size_t n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            n += im.at(x, y, 0) < 0.99f || im.at(x, y, 1) < 0.99f || im.at(x, y, 2) < 0.99f;
    return n;
}

bool allValuesInRange(const fur::Image& im)
{
    for (float v : im.pixels)
        if (!(v >= 0.0f && v <= 1.0f))
            return false;
    return true;
}

PlotSeries sampleSeries(const std::string& name, const std::array<float, 3>& colour, double offset)
{
    PlotSeries s;
    s.name = name;
    s.colour = colour;
    for (int i = 0; i < 5; ++i)
        s.points.push_back({0.5 * (i + 1) + offset, 25.0 + 4.0 * i, std::to_string(8 << i)});
    return s;
}

const PlotAxes kAxes{"Frame time vs error", "frame time (ms)", "PSNR (dB)", false};

TEST(Plot, RequestedSizeWithOpaqueWhiteBackground)
{
    const fur::Image im = furcli::plotSeries({sampleSeries("leopard", kOrange, 0.0)}, kAxes, 640, 400);
    ASSERT_EQ(im.width, 640);
    ASSERT_EQ(im.height, 400);
    ASSERT_EQ(im.channels, 4);
    for (int c = 0; c < 4; ++c) {
        EXPECT_FLOAT_EQ(im.at(0, 0, c), 1.0f);
        EXPECT_FLOAT_EQ(im.at(639, 399, c), 1.0f);
    }
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            ASSERT_FLOAT_EQ(im.at(x, y, 3), 1.0f);
    EXPECT_TRUE(allValuesInRange(im));
}

TEST(Plot, DefaultSize)
{
    const fur::Image im = furcli::plotSeries({}, kAxes);
    EXPECT_EQ(im.width, 960);
    EXPECT_EQ(im.height, 600);
}

TEST(Plot, EverySeriesColourIsDrawn)
{
    const fur::Image im =
        furcli::plotSeries({sampleSeries("leopard", kOrange, 0.0), sampleSeries("moss", kBlue, 0.3)}, kAxes);
    EXPECT_TRUE(hasColour(im, kOrange));
    EXPECT_TRUE(hasColour(im, kBlue));
}

TEST(Plot, AxesAndTextDrawSomethingWithoutData)
{
    const fur::Image im = furcli::plotSeries({}, kAxes, 480, 300);
    EXPECT_GT(nonWhitePixels(im), 1000u); // frame, ticks, tick labels, title
    EXPECT_FALSE(hasColour(im, kOrange));
}

TEST(Plot, NonFiniteValuesAreSkipped)
{
    const double inf = std::numeric_limits<double>::infinity();
    PlotSeries s = sampleSeries("leopard", kOrange, 0.0);
    s.points.push_back({3.0, inf, "reference"}); // an identical image: infinite PSNR
    s.points.push_back({std::nan(""), 30.0, "nan"});
    s.points.push_back({-inf, 30.0, ""});
    const fur::Image withInf = furcli::plotSeries({s}, kAxes, 640, 400);
    const fur::Image without = furcli::plotSeries({sampleSeries("leopard", kOrange, 0.0)}, kAxes, 640, 400);
    EXPECT_TRUE(allValuesInRange(withInf));
    // Skipped points change nothing: not the axis range, not a line, not a label.
    EXPECT_EQ(withInf.pixels, without.pixels);
}

TEST(Plot, OnlyNonFiniteValuesStillGiveAPlot)
{
    const double inf = std::numeric_limits<double>::infinity();
    PlotSeries s;
    s.name = "identical";
    s.colour = kOrange;
    s.points = {{1.0, inf, ""}, {2.0, inf, ""}};
    const fur::Image im = furcli::plotSeries({s}, kAxes, 320, 200);
    EXPECT_EQ(im.width, 320);
    EXPECT_TRUE(allValuesInRange(im));
}

TEST(Plot, LogAxisSkipsNonPositiveX)
{
    PlotAxes axes = kAxes;
    axes.logX = true;
    PlotSeries s = sampleSeries("leopard", kOrange, 0.0);
    const fur::Image without = furcli::plotSeries({s}, axes, 640, 400);
    s.points.push_back({0.0, 31.0, "zero"});
    s.points.push_back({-2.0, 31.0, "negative"});
    const fur::Image with = furcli::plotSeries({s}, axes, 640, 400);
    EXPECT_EQ(with.pixels, without.pixels);
    EXPECT_TRUE(hasColour(with, kOrange));
}

TEST(Plot, SinglePointAndTinyImagesDoNotFail)
{
    PlotSeries s;
    s.colour = kBlue;
    s.points = {{2.0, 30.0, "only"}};
    EXPECT_TRUE(hasColour(furcli::plotSeries({s}, kAxes, 400, 300), kBlue));
    for (bool logX : {false, true}) {
        PlotAxes axes = kAxes;
        axes.logX = logX;
        const fur::Image tiny = furcli::plotSeries({s}, axes, 3, 2);
        EXPECT_EQ(tiny.width, 3);
        EXPECT_EQ(tiny.height, 2);
    }
}

TEST(Plot, BadSizeThrows)
{
    EXPECT_THROW(furcli::plotSeries({}, kAxes, 0, 100), fur::Error);
    EXPECT_THROW(furcli::plotSeries({}, kAxes, 100, -1), fur::Error);
}

TEST(PlotFont, PrintableGlyphsDifferAndOthersShowQuestionMark)
{
    // Every printable character but space has ink, and no two share a bitmap.
    for (int a = 33; a <= 126; ++a) {
        const auto& rows = furcli::glyphRows(char(a));
        bool ink = false;
        for (auto r : rows)
            ink = ink || r != 0;
        EXPECT_TRUE(ink) << char(a);
        for (int b = a + 1; b <= 126; ++b)
            EXPECT_NE(rows, furcli::glyphRows(char(b))) << char(a) << " and " << char(b);
    }
    EXPECT_EQ(furcli::glyphRows('\n'), furcli::glyphRows('?'));
    EXPECT_EQ(furcli::glyphRows(char(200)), furcli::glyphRows('?'));
}

} // namespace
