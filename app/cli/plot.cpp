#include "plot.hpp"

#include <fur/base/error.hpp>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <utility>

namespace furcli {

namespace {

constexpr const char* kFont = "DejaVu Sans";
constexpr double kMarkerRadius = 3.5;
constexpr double kLabelGap = 3.0;

using Colour = std::array<float, 3>;

struct Range {
    double min = 0.0, max = 1.0;
};

bool placeable(const PlotPoint& p, bool logX)
{
    return std::isfinite(p.x) && std::isfinite(p.y) && (!logX || p.x > 0.0);
}

// Round steps of 1, 2 or 5 times a power of ten, about `count` across.
double niceStep(double span, int count)
{
    const double raw = span / std::max(count, 1);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (raw <= m * power)
            return m * power;
    return 10.0 * power;
}

// The data's range widened to tick values; a fixed end stays as given.
Range axisRange(const std::vector<PlotPanel>& panels, bool x, bool log, double fixedMin, double fixedMax)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const PlotPanel& panel : panels)
        for (const PlotSeries& s : panel.series)
            for (const PlotPoint& p : s.points)
                if (placeable(p, log && x)) {
                    const double v = x ? (log ? std::log10(p.x) : p.x) : p.y;
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
    if (!(lo <= hi)) { // no data
        lo = 0.0;
        hi = 1.0;
    }
    if (hi - lo < 1e-9) {
        lo -= 0.5;
        hi += 0.5;
    }
    if (log) {
        lo = std::floor(lo * 2.0) / 2.0; // half decades
        hi = std::ceil(hi * 2.0) / 2.0;
    } else {
        const double step = niceStep(hi - lo, 5);
        lo = std::floor(lo / step) * step;
        hi = std::ceil(hi / step) * step;
    }
    Range r{log ? std::pow(10.0, lo) : lo, log ? std::pow(10.0, hi) : hi};
    if (std::isfinite(fixedMin))
        r.min = fixedMin;
    if (std::isfinite(fixedMax))
        r.max = fixedMax;
    if (!(r.max > r.min))
        r.max = r.min + 1.0;
    return r;
}

std::vector<double> ticks(const Range& r, bool log)
{
    std::vector<double> out;
    if (log) {
        const double decades = std::log10(r.max) - std::log10(r.min);
        const std::vector<double> multiples =
            decades <= 2.0 ? std::vector<double>{1, 2, 5} : std::vector<double>{1};
        for (double e = std::floor(std::log10(r.min)); e <= std::ceil(std::log10(r.max)); e += 1.0)
            for (double m : multiples) {
                const double v = m * std::pow(10.0, e);
                if (v >= r.min * (1 - 1e-9) && v <= r.max * (1 + 1e-9))
                    out.push_back(v);
            }
        return out;
    }
    const double step = niceStep(r.max - r.min, 5);
    for (double v = std::ceil(r.min / step - 1e-9) * step; v <= r.max + step * 1e-9; v += step)
        out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    return out;
}

std::string tickText(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}

class Painter {
public:
    explicit Painter(cairo_t* cr) : m_cr(cr) {}
    void colour(const Colour& c, double alpha = 1.0) { cairo_set_source_rgba(m_cr, c[0], c[1], c[2], alpha); }
    void font(double size, bool bold = false)
    {
        cairo_select_font_face(m_cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                               bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(m_cr, size);
    }
    // The text's box when its left end of the baseline is at (0, 0).
    PlotRect extent(const std::string& text) const
    {
        cairo_text_extents_t e;
        cairo_text_extents(m_cr, text.c_str(), &e);
        return {e.x_bearing, e.y_bearing, e.width, e.height};
    }
    // Draws text with its box's top-left corner at (x, y); returns the box.
    PlotRect text(const std::string& text, double x, double y)
    {
        const PlotRect e = extent(text);
        cairo_move_to(m_cr, x - e.x, y - e.y);
        cairo_show_text(m_cr, text.c_str());
        return {x, y, e.width, e.height};
    }
    void line(double x0, double y0, double x1, double y1, double width)
    {
        cairo_set_line_width(m_cr, width);
        cairo_move_to(m_cr, x0, y0);
        cairo_line_to(m_cr, x1, y1);
        cairo_stroke(m_cr);
    }
    cairo_t* context() const { return m_cr; }

private:
    cairo_t* m_cr;
};

struct Mapping {
    PlotRect area;
    Range x, y;
    bool logX = false;
    double px(double v) const
    {
        const double t = logX ? (std::log10(v) - std::log10(x.min)) / (std::log10(x.max) - std::log10(x.min))
                              : (v - x.min) / (x.max - x.min);
        return area.x + t * area.width;
    }
    double py(double v) const { return area.y + (y.max - v) / (y.max - y.min) * area.height; }
};

// Label boxes tried around a marker, in order: right, left, above, below
// (each a little up or down first).
std::vector<PlotRect> labelCandidates(double x, double y, const PlotRect& size)
{
    const double w = size.width, h = size.height, r = kMarkerRadius + kLabelGap;
    return {
        {x + r, y - h - 1.0, w, h}, {x + r, y + 1.0, w, h},       {x - r - w, y - h - 1.0, w, h},
        {x - r - w, y + 1.0, w, h}, {x - w / 2, y - r - h, w, h}, {x - w / 2, y + r, w, h},
    };
}

bool inside(const PlotRect& inner, const PlotRect& outer)
{
    return inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.width <= outer.x + outer.width &&
           inner.y + inner.height <= outer.y + outer.height;
}

void drawPanel(Painter& p, const PlotPanel& panel, const Mapping& m, bool tickLabelsX, bool tickLabelsY,
               const std::vector<double>& xTicks, const std::vector<double>& yTicks,
               std::vector<PlotRect>& labels)
{
    cairo_t* cr = p.context();
    const PlotRect& a = m.area;
    const Colour grid{0.9f, 0.9f, 0.9f}, frame{0.35f, 0.35f, 0.35f}, ink{0.1f, 0.1f, 0.1f};
    p.colour(grid);
    for (double t : xTicks)
        p.line(m.px(t), a.y, m.px(t), a.y + a.height, 1.0);
    for (double t : yTicks)
        p.line(a.x, m.py(t), a.x + a.width, m.py(t), 1.0);
    p.colour(frame);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, a.x, a.y, a.width, a.height);
    cairo_stroke(cr);
    p.font(11.0);
    p.colour(ink);
    if (tickLabelsX)
        for (double t : xTicks) {
            const std::string s = tickText(t);
            const PlotRect e = p.extent(s);
            p.text(s, m.px(t) - e.width / 2, a.y + a.height + 5.0);
        }
    if (tickLabelsY)
        for (double t : yTicks) {
            const std::string s = tickText(t);
            const PlotRect e = p.extent(s);
            p.text(s, a.x - e.width - 5.0, m.py(t) - e.height / 2);
        }
    p.font(12.0, true);
    p.text(panel.title, a.x + 6.0, a.y + 6.0);

    // Lines and markers inside the data area only.
    cairo_save(cr);
    cairo_rectangle(cr, a.x, a.y, a.width, a.height);
    cairo_clip(cr);
    std::vector<PlotRect> taken;
    for (const PlotSeries& s : panel.series) {
        p.colour(s.colour);
        cairo_set_line_width(cr, 2.0);
        bool started = false;
        for (const PlotPoint& pt : s.points) {
            if (!placeable(pt, m.logX))
                continue;
            if (s.connect && started)
                cairo_line_to(cr, m.px(pt.x), m.py(pt.y));
            else
                cairo_move_to(cr, m.px(pt.x), m.py(pt.y));
            started = true;
        }
        cairo_stroke(cr);
        for (const PlotPoint& pt : s.points) {
            if (!placeable(pt, m.logX))
                continue;
            cairo_arc(cr, m.px(pt.x), m.py(pt.y), kMarkerRadius, 0.0, 2.0 * M_PI);
            cairo_fill(cr);
            taken.push_back({m.px(pt.x) - kMarkerRadius, m.py(pt.y) - kMarkerRadius, 2 * kMarkerRadius,
                             2 * kMarkerRadius});
        }
    }
    cairo_restore(cr);
    // The panel's title is taken too.
    p.font(12.0, true);
    const PlotRect titleBox = p.extent(panel.title);
    taken.push_back({a.x + 6.0, a.y + 6.0, titleBox.width, titleBox.height});

    p.font(10.0);
    for (const PlotSeries& s : panel.series) {
        for (const PlotPoint& pt : s.points) {
            if (pt.label.empty() || !placeable(pt, m.logX))
                continue;
            const PlotRect size = p.extent(pt.label);
            for (const PlotRect& c : labelCandidates(m.px(pt.x), m.py(pt.y), size)) {
                if (!inside(c, a) ||
                    std::any_of(taken.begin(), taken.end(), [&](const PlotRect& t) { return t.overlaps(c); }))
                    continue;
                p.colour({s.colour[0] * 0.6f, s.colour[1] * 0.6f, s.colour[2] * 0.6f});
                p.text(pt.label, c.x, c.y);
                taken.push_back(c);
                labels.push_back(c);
                break;
            }
        }
    }
}

} // namespace

Plot plotPanels(const std::vector<PlotPanel>& panels, const PlotAxes& axes, int width, int height)
{
    if (width < 1 || height < 1)
        throw fur::Error::at("plot", std::to_string(width) + "x" + std::to_string(height),
                             "the size must be at least 1x1");
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), &cairo_surface_destroy);
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), &cairo_destroy);
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
        throw fur::Error::at("plot", "cairo", cairo_status_to_string(cairo_status(cr.get())));
    cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);
    cairo_paint(cr.get());
    Painter p(cr.get());

    Plot plot;
    const Range xr = axisRange(panels, true, axes.logX, axes.xMin, axes.xMax);
    const Range yr = axisRange(panels, false, false, axes.yMin, axes.yMax);
    plot.layout.xMin = xr.min;
    plot.layout.xMax = xr.max;
    plot.layout.yMin = yr.min;
    plot.layout.yMax = yr.max;
    const std::vector<double> xTicks = ticks(xr, axes.logX), yTicks = ticks(yr, false);

    // Title on top, the legend under it, the axis labels at the bottom and left.
    const Colour ink{0.1f, 0.1f, 0.1f};
    p.colour(ink);
    p.font(16.0, true);
    const PlotRect titleBox = p.text(axes.title, 12.0, 10.0);
    double top = titleBox.y + std::max(titleBox.height, 16.0) + 10.0;
    p.font(12.0);
    double legendX = 12.0;
    std::set<std::string> named;
    for (const PlotPanel& panel : panels)
        for (const PlotSeries& s : panel.series) {
            if (s.name.empty() || !named.insert(s.name).second)
                continue;
            p.colour(s.colour);
            p.line(legendX, top + 7.0, legendX + 22.0, top + 7.0, 3.0);
            p.colour(ink);
            legendX += 28.0 + p.text(s.name, legendX + 28.0, top).width + 18.0;
        }
    if (!named.empty())
        top += 24.0;
    p.font(13.0);
    const PlotRect xLabel = p.extent(axes.xLabel);
    p.text(axes.xLabel, (width - xLabel.width) / 2, height - xLabel.height - 8.0);
    const PlotRect yLabel = p.extent(axes.yLabel);
    cairo_save(cr.get());
    cairo_translate(cr.get(), 10.0, (top + height) / 2 + yLabel.width / 2);
    cairo_rotate(cr.get(), -M_PI / 2);
    p.text(axes.yLabel, 0.0, 0.0);
    cairo_restore(cr.get());

    const int count = std::max<int>(1, int(panels.size()));
    const int columns = int(std::ceil(std::sqrt(double(count))));
    const int rows = (count + columns - 1) / columns;
    const double left = 70.0, right = 16.0, bottom = 54.0, gap = 14.0;
    const double cellW = (width - left - right - gap * (columns - 1)) / columns;
    const double cellH = (height - top - bottom - gap * (rows - 1)) / rows;
    for (int i = 0; i < int(panels.size()); ++i) {
        const int row = i / columns, column = i % columns;
        Mapping m;
        m.area = {left + column * (cellW + gap), top + row * (cellH + gap), std::max(cellW, 1.0),
                  std::max(cellH, 1.0)};
        m.x = xr;
        m.y = yr;
        m.logX = axes.logX;
        // Tick labels on the outer panels: the bottom one of each column, the left column.
        const bool bottomOfColumn = i + columns >= int(panels.size());
        drawPanel(p, panels[std::size_t(i)], m, bottomOfColumn, column == 0, xTicks, yTicks,
                  plot.layout.labels);
        plot.layout.panels.push_back(m.area);
    }

    cairo_surface_flush(surface.get());
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    plot.image = fur::Image(width, height, 4);
    for (int y = 0; y < height; ++y) {
        const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::ptrdiff_t(y) * stride);
        for (int x = 0; x < width; ++x) {
            const std::uint32_t argb = row[x]; // opaque: premultiplied is plain
            plot.image.at(x, y, 0) = float((argb >> 16) & 0xff) / 255.0f;
            plot.image.at(x, y, 1) = float((argb >> 8) & 0xff) / 255.0f;
            plot.image.at(x, y, 2) = float(argb & 0xff) / 255.0f;
            plot.image.at(x, y, 3) = 1.0f;
        }
    }
    return plot;
}

} // namespace furcli
