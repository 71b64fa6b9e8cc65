#pragma once
// A small scatter/line plot rendered straight into an image, so that
// `fur bench` can show frame time against error without a plotting library.

#include <fur/image/image.hpp>

#include <array>
#include <string>
#include <vector>

namespace furcli {

struct PlotPoint {
    double x = 0.0;
    double y = 0.0;
    std::string label; // drawn next to the point (may be empty)
};

struct PlotSeries {
    std::string name;              // legend entry; series with empty names are left out of the legend
    std::vector<PlotPoint> points; // in drawing order
    std::array<float, 3> colour{0.0f, 0.0f, 0.0f}; // RGB in [0,1]
    bool connect = true;                           // lines between consecutive drawn points
};

struct PlotAxes {
    std::string title, xLabel, yLabel;
    bool logX = false;
};

// RGBA image, white background: axes with round-numbered ticks (powers of 10
// when logX), grid, labels, title, legend, lines, markers and point labels.
// Points with a non-finite coordinate (an infinite PSNR) or, with logX, x <= 0
// cannot be placed and are skipped; lines join the drawn neighbours.
// Throws fur::Error for a width or height below 1.
fur::Image plotSeries(const std::vector<PlotSeries>& series, const PlotAxes& axes, int width = 960,
                      int height = 600);

} // namespace furcli
