#pragma once
// `fur bench`'s time-against-error plot, drawn with Cairo and a real font:
// one small panel per preset on shared axes, point labels placed where they
// collide with no other label or marker (left out where no place is free).

#include <fur/image/image.hpp>

#include <array>
#include <limits>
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

struct PlotPanel {
    std::string title;
    std::vector<PlotSeries> series;
};

struct PlotAxes {
    std::string title, xLabel, yLabel;
    bool logX = false;
    // The shared ranges; NaN: from the data, widened to round tick values.
    double xMin = std::numeric_limits<double>::quiet_NaN(), xMax = std::numeric_limits<double>::quiet_NaN();
    double yMin = std::numeric_limits<double>::quiet_NaN(), yMax = std::numeric_limits<double>::quiet_NaN();
};

// Pixel rectangles, x right and y down from the image's top-left corner.
struct PlotRect {
    double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
    bool overlaps(const PlotRect& o) const
    {
        return x < o.x + o.width && o.x < x + width && y < o.y + o.height && o.y < y + height;
    }
};

// Where things went: each panel's data area (the axes' ranges map onto its
// edges: xMin to the left, yMax to the top) and every point label drawn.
struct PlotLayout {
    double xMin = 0.0, xMax = 1.0, yMin = 0.0, yMax = 1.0;
    std::vector<PlotRect> panels;
    std::vector<PlotRect> labels;
};

struct Plot {
    fur::Image image; // RGBA, white background
    PlotLayout layout;
};

// Panels in a grid (columns = ceil(sqrt(count))), each with a frame, grid,
// ticks (powers of 10 and their 2 and 5 multiples when logX), its title, its
// series' lines, markers and labels; tick labels on the outer panels only;
// the title, axis labels and one legend of the series names shared. Points
// with a non-finite coordinate (an infinite PSNR) or, with logX, x <= 0 cannot
// be placed and are skipped; lines join the drawn neighbours. Throws
// fur::Error for a width or height below 1.
Plot plotPanels(const std::vector<PlotPanel>& panels, const PlotAxes& axes, int width = 1200,
                int height = 800);

} // namespace furcli
