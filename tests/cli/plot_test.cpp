// The benchmark's time-vs-error plot: properties a picture must have
// (points where their axes put them, labels that do not collide, text that
// is drawn), checked without comparing against a stored image.

#include "plot.hpp"

#include <fur/base/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using furcli::PlotAxes;
using furcli::PlotPanel;
using furcli::PlotPoint;
using furcli::PlotSeries;

constexpr std::array<float, 3> kOrange{0.85f, 0.37f, 0.0f};
constexpr std::array<float, 3> kBlue{0.0f, 0.45f, 0.7f};

bool near(const fur::Image& im, int x, int y, const std::array<float, 3>& c, float tolerance = 0.02f)
{
    return std::abs(im.at(x, y, 0) - c[0]) < tolerance && std::abs(im.at(x, y, 1) - c[1]) < tolerance &&
           std::abs(im.at(x, y, 2) - c[2]) < tolerance;
}

struct Blob {
    double x = 0.0, y = 0.0;
    int pixels = 0;
};
Blob blobOf(const fur::Image& im, const std::array<float, 3>& c, int x0 = 0, int y0 = 0, int x1 = -1,
            int y1 = -1)
{
    Blob b;
    for (int y = y0; y < (y1 < 0 ? im.height : y1); ++y)
        for (int x = x0; x < (x1 < 0 ? im.width : x1); ++x)
            if (near(im, x, y, c)) {
                b.x += x + 0.5;
                b.y += y + 0.5;
                ++b.pixels;
            }
    if (b.pixels > 0) {
        b.x /= b.pixels;
        b.y /= b.pixels;
    }
    return b;
}

std::size_t darkPixels(const fur::Image& im, const furcli::PlotRect& r)
{
    std::size_t n = 0;
    for (int y = int(r.y); y < int(r.y + r.height); ++y)
        for (int x = int(r.x); x < int(r.x + r.width); ++x)
            n += im.at(x, y, 0) + im.at(x, y, 1) + im.at(x, y, 2) < 2.4f;
    return n;
}

PlotSeries series(const std::string& name, const std::array<float, 3>& colour, std::vector<PlotPoint> points,
                  bool connect = false)
{
    PlotSeries s;
    s.name = name;
    s.colour = colour;
    s.points = std::move(points);
    s.connect = connect;
    return s;
}

PlotAxes fixedAxes(bool logX)
{
    PlotAxes a;
    a.title = "Frame time against error";
    a.xLabel = "frame time (ms)";
    a.yLabel = "PSNR (dB)";
    a.logX = logX;
    a.xMin = logX ? 1.0 : 0.0;
    a.xMax = logX ? 1000.0 : 100.0;
    a.yMin = 20.0;
    a.yMax = 60.0;
    return a;
}

} // namespace

TEST(Plot, APointLandsWhereItsAxesMapIt)
{
    // x = 10 ms on a log axis from 1 to 1000 is a third of the way across;
    // y = 50 dB from 20 to 60 is a quarter of the way down.
    const auto plot = furcli::plotPanels({{"leopard", {series("a", kOrange, {{10.0, 50.0, ""}})}}},
                                         fixedAxes(true), 800, 500);
    ASSERT_EQ(plot.layout.panels.size(), 1u);
    const furcli::PlotRect& a = plot.layout.panels[0];
    const Blob marker =
        blobOf(plot.image, kOrange, int(a.x), int(a.y), int(a.x + a.width), int(a.y + a.height));
    ASSERT_GT(marker.pixels, 20);
    EXPECT_NEAR(marker.x, a.x + a.width / 3.0, 1.0);
    EXPECT_NEAR(marker.y, a.y + a.height / 4.0, 1.0);
    // Linear x: 75 of 0..100 three quarters across, 30 dB three quarters down.
    const auto linear =
        furcli::plotPanels({{"", {series("b", kBlue, {{75.0, 30.0, ""}})}}}, fixedAxes(false), 800, 500);
    const furcli::PlotRect& b = linear.layout.panels[0];
    const Blob m2 = blobOf(linear.image, kBlue, int(b.x), int(b.y), int(b.x + b.width), int(b.y + b.height));
    EXPECT_NEAR(m2.x, b.x + b.width * 0.75, 1.0);
    EXPECT_NEAR(m2.y, b.y + b.height * 0.75, 1.0);
}

TEST(Plot, PanelsShareTheirAxes)
{
    // The same point in two panels sits at the same place in each.
    const std::vector<PlotPanel> panels = {
        {"one", {series("a", kOrange, {{20.0, 40.0, ""}})}},
        {"two", {series("a", kOrange, {{20.0, 40.0, ""}, {200.0, 25.0, ""}})}}};
    const auto plot = furcli::plotPanels(panels, fixedAxes(true), 900, 500);
    ASSERT_EQ(plot.layout.panels.size(), 2u);
    const auto& p0 = plot.layout.panels[0];
    const auto& p1 = plot.layout.panels[1];
    EXPECT_DOUBLE_EQ(p0.width, p1.width);
    EXPECT_DOUBLE_EQ(p0.height, p1.height);
    const Blob a =
        blobOf(plot.image, kOrange, int(p0.x), int(p0.y), int(p0.x + p0.width), int(p0.y + p0.height));
    const Blob b =
        blobOf(plot.image, kOrange, int(p1.x), int(p1.y), int(p1.x + p1.width / 2), int(p1.y + p1.height));
    EXPECT_NEAR(a.x - p0.x, b.x - p1.x, 1.0);
    EXPECT_NEAR(a.y - p0.y, b.y - p1.y, 1.0);
}

TEST(Plot, RangesFromTheDataAreWidenedToRoundTicks)
{
    PlotAxes axes = fixedAxes(true);
    axes.xMin = axes.xMax = axes.yMin = axes.yMax = std::numeric_limits<double>::quiet_NaN();
    const auto plot = furcli::plotPanels({{"", {series("a", kOrange, {{3.0, 31.0, ""}, {40.0, 47.0, ""}})}}},
                                         axes, 800, 500);
    EXPECT_DOUBLE_EQ(plot.layout.yMin, 30.0);
    EXPECT_DOUBLE_EQ(plot.layout.yMax, 50.0);
    EXPECT_NEAR(plot.layout.xMin, 1.0, 1e-12);  // log10(3) = 0.48 down to half a decade: 10^0
    EXPECT_NEAR(plot.layout.xMax, 100.0, 1e-9); // log10(40) = 1.6 up to the next half decade, 10^2
}

TEST(Plot, LabelsNeverOverlapEachOtherAndAreDrawn)
{
    // Twenty labelled points bunched together: some labels must move, and
    // those that find no free place are left out rather than overprinted.
    std::vector<PlotPoint> points;
    for (int i = 0; i < 20; ++i)
        points.push_back({10.0 + 0.4 * i, 40.0 + 0.15 * (i % 5), std::to_string(8 << (i % 6))});
    const auto plot =
        furcli::plotPanels({{"crowded", {series("a", kOrange, points, true)}}}, fixedAxes(true), 600, 400);
    const auto& labels = plot.layout.labels;
    ASSERT_GE(labels.size(), 4u);
    EXPECT_LT(labels.size(), 20u) << "a crowd this close cannot show every label";
    for (std::size_t i = 0; i < labels.size(); ++i) {
        EXPECT_GT(darkPixels(plot.image, labels[i]), 3u) << "label " << i << " has ink";
        for (std::size_t j = i + 1; j < labels.size(); ++j)
            EXPECT_FALSE(labels[i].overlaps(labels[j])) << i << " and " << j;
    }
    // Spread out, every label fits.
    std::vector<PlotPoint> spread;
    for (int i = 0; i < 5; ++i)
        spread.push_back({2.0 * std::pow(4.0, i), 25.0 + 7.0 * i, std::to_string(i)});
    EXPECT_EQ(furcli::plotPanels({{"", {series("a", kBlue, spread)}}}, fixedAxes(true), 900, 600)
                  .layout.labels.size(),
              5u);
}

TEST(Plot, TitleLegendAndAxisLabelsAreText)
{
    const auto plot = furcli::plotPanels({{"leopard", {series("near", kOrange, {{10.0, 30.0, ""}})}}},
                                         fixedAxes(true), 800, 500);
    EXPECT_GT(darkPixels(plot.image, {10, 8, 300, 22}), 100u) << "the title";
    EXPECT_GT(darkPixels(plot.image, {300, 470, 200, 30}), 50u) << "the x axis label";
    const Blob legendLine = blobOf(plot.image, kOrange, 0, 0, 800, int(plot.layout.panels[0].y));
    EXPECT_GT(legendLine.pixels, 30) << "the legend's swatch above the panels";
}

TEST(Plot, NonFiniteAndNonPositiveValuesAreSkipped)
{
    const auto with = furcli::plotPanels({{"",
                                           {series("a", kOrange,
                                                   {{10.0, 40.0, ""},
                                                    {20.0, std::numeric_limits<double>::infinity(), ""},
                                                    {-3.0, 30.0, ""},
                                                    {std::nan(""), 30.0, ""}},
                                                   true)}}},
                                         fixedAxes(true), 640, 400);
    const auto without = furcli::plotPanels({{"", {series("a", kOrange, {{10.0, 40.0, ""}}, true)}}},
                                            fixedAxes(true), 640, 400);
    EXPECT_EQ(with.image.pixels, without.image.pixels);
}

TEST(Plot, OpaqueWhiteBackgroundAtTheRequestedSizeAndTinySizes)
{
    const auto plot = furcli::plotPanels({}, fixedAxes(false), 640, 400);
    EXPECT_EQ(plot.image.width, 640);
    EXPECT_EQ(plot.image.height, 400);
    for (int c = 0; c < 4; ++c) {
        EXPECT_FLOAT_EQ(plot.image.at(639, 0, c), 1.0f);
        EXPECT_FLOAT_EQ(plot.image.at(639, 399, c), 1.0f);
    }
    EXPECT_EQ(furcli::plotPanels({{"", {series("a", kBlue, {{10.0, 30.0, "x"}})}}}, fixedAxes(true), 3, 2)
                  .image.width,
              3);
    EXPECT_THROW(furcli::plotPanels({}, fixedAxes(false), 0, 100), fur::Error);
    EXPECT_THROW(furcli::plotPanels({}, fixedAxes(false), 100, -1), fur::Error);
}
