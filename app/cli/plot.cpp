#include "plot.hpp"

#include "plot_font.hpp"

#include <fur/base/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

namespace furcli {

namespace {

using Colour = std::array<float, 3>;

constexpr Colour kInk{0.1f, 0.1f, 0.1f};
constexpr Colour kFrame{0.35f, 0.35f, 0.35f};
constexpr Colour kGrid{0.9f, 0.9f, 0.9f};
constexpr Colour kWhite{1.0f, 1.0f, 1.0f};

constexpr int kTextScale = 2; // 5x7 glyphs are too small to read unscaled
constexpr int kTitleScale = 3;
constexpr int kTickLength = 6;
constexpr int kGap = 8;
constexpr double kLineWidth = 2.0;
constexpr double kMarkerRadius = 4.0;
constexpr std::size_t kMaxLegendChars = 28;
constexpr int kSwatch = 28; // legend line length

int textWidth(std::string_view s, int scale)
{
    return s.empty() ? 0 : int(s.size()) * (kGlyphWidth + 1) * scale - scale;
}

int textHeight(int scale)
{
    return kGlyphHeight * scale;
}

class Canvas {
public:
    Canvas(int width, int height) : m_image(width, height, 4)
    {
        std::fill(m_image.pixels.begin(), m_image.pixels.end(), 1.0f);
    }

    void blend(int x, int y, const Colour& c, double coverage)
    {
        if (x < 0 || y < 0 || x >= m_image.width || y >= m_image.height || !(coverage > 0.0))
            return;
        const float a = float(std::min(coverage, 1.0));
        for (int k = 0; k < 3; ++k) {
            float& p = m_image.at(x, y, k);
            p += (c[std::size_t(k)] - p) * a;
        }
    }

    // Half-open [x0, x1) x [y0, y1).
    void fillRect(int x0, int y0, int x1, int y1, const Colour& c)
    {
        for (int y = std::max(y0, 0); y < std::min(y1, m_image.height); ++y)
            for (int x = std::max(x0, 0); x < std::min(x1, m_image.width); ++x)
                blend(x, y, c, 1.0);
    }

    // Anti-aliased through the distance from each pixel centre to the segment:
    // simple, and round caps make consecutive segments join without gaps.
    void line(double x0, double y0, double x1, double y1, double width, const Colour& c)
    {
        const double r = width / 2.0;
        const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
        forEachPixelNear(std::min(x0, x1) - r, std::min(y0, y1) - r, std::max(x0, x1) + r,
                         std::max(y0, y1) + r, [&](int x, int y) {
                             const double px = x + 0.5, py = y + 0.5;
                             const double t =
                                 len2 > 0.0 ? std::clamp(((px - x0) * dx + (py - y0) * dy) / len2, 0.0, 1.0)
                                            : 0.0;
                             const double dist = std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
                             blend(x, y, c, r + 0.5 - dist);
                         });
    }

    void disc(double cx, double cy, double r, const Colour& c)
    {
        forEachPixelNear(cx - r, cy - r, cx + r, cy + r, [&](int x, int y) {
            blend(x, y, c, r + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy));
        });
    }

    // (x, y) is the top-left corner of the text.
    void text(int x, int y, std::string_view s, int scale, const Colour& c)
    {
        forEachGlyphBlock(s, scale, [&](int along, int down) {
            fillRect(x + along, y + down, x + along + scale, y + down + scale, c);
        });
    }

    // Reads bottom to top (a y-axis label); (x, y) is the top-left corner of
    // the rotated box, textHeight wide and textWidth tall.
    void textUp(int x, int y, std::string_view s, int scale, const Colour& c)
    {
        const int boxHeight = textWidth(s, scale);
        forEachGlyphBlock(s, scale, [&](int along, int down) {
            const int bx = x + down, by = y + boxHeight - along - scale;
            fillRect(bx, by, bx + scale, by + scale, c);
        });
    }

    // A white outline first keeps labels readable where they cross lines.
    void haloText(int x, int y, std::string_view s, int scale, const Colour& c)
    {
        for (int oy = -1; oy <= 1; ++oy)
            for (int ox = -1; ox <= 1; ++ox)
                if (ox != 0 || oy != 0)
                    text(x + ox, y + oy, s, scale, kWhite);
        text(x, y, s, scale, c);
    }

    fur::Image take() { return std::move(m_image); }

private:
    template <class F> void forEachPixelNear(double x0, double y0, double x1, double y1, F&& f)
    {
        // Clamped first, so a far-off coordinate costs nothing.
        const int ix0 = int(std::clamp(std::floor(x0) - 1.0, 0.0, double(m_image.width)));
        const int iy0 = int(std::clamp(std::floor(y0) - 1.0, 0.0, double(m_image.height)));
        const int ix1 = int(std::clamp(std::ceil(x1) + 1.0, 0.0, double(m_image.width)));
        const int iy1 = int(std::clamp(std::ceil(y1) + 1.0, 0.0, double(m_image.height)));
        for (int y = iy0; y < iy1; ++y)
            for (int x = ix0; x < ix1; ++x)
                f(x, y);
    }

    template <class F> static void forEachGlyphBlock(std::string_view s, int scale, F&& f)
    {
        for (std::size_t i = 0; i < s.size(); ++i) {
            const auto& rows = glyphRows(s[i]);
            for (int gy = 0; gy < kGlyphHeight; ++gy)
                for (int gx = 0; gx < kGlyphWidth; ++gx)
                    if (rows[std::size_t(gy)] & (1u << (kGlyphWidth - 1 - gx)))
                        f((int(i) * (kGlyphWidth + 1) + gx) * scale, gy * scale);
        }
    }

    fur::Image m_image;
};

struct Tick {
    double at = 0.0;   // in axis space (log10 of the value on a log axis)
    std::string label; // empty: a minor tick
};

struct Axis {
    double lo = 0.0, hi = 1.0; // axis space
    bool log = false;
    std::vector<Tick> ticks;

    double fraction(double value) const { return ((log ? std::log10(value) : value) - lo) / (hi - lo); }
};

std::string formatFixed(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

// 1, 2 or 5 times a power of ten, so that tick labels are round numbers.
double niceStep(double span, int targetTicks)
{
    const double raw = span / std::max(targetTicks, 1);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / magnitude;
    return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * magnitude;
}

Axis linearAxis(double min, double max, int targetTicks)
{
    if (!(max > min)) {
        const double pad = min == 0.0 ? 1.0 : std::abs(min) * 0.1;
        min -= pad;
        max += pad;
    }
    // A little room so that extreme points do not sit on the frame.
    const double pad = (max - min) * 0.04;
    min -= pad;
    max += pad;
    Axis axis;
    const double step = niceStep(max - min, targetTicks);
    const double count = (std::ceil(max / step) - std::floor(min / step));
    if (!std::isfinite(step) || !(step > 0.0) || !std::isfinite(count) || count > 1000.0 ||
        std::max(std::abs(min), std::abs(max)) / step > 1e15) {
        // Ranges near the limits of double: no round numbers, but still a plot.
        axis.lo = min;
        axis.hi = max;
        axis.ticks = {{min, formatFixed(min, 3)}, {max, formatFixed(max, 3)}};
        return axis;
    }
    const int decimals = std::max(0, int(std::ceil(-std::log10(step) - 1e-9)));
    const long long first = (long long)std::floor(min / step), last = (long long)std::ceil(max / step);
    axis.lo = double(first) * step;
    axis.hi = double(last) * step;
    for (long long k = first; k <= last; ++k)
        axis.ticks.push_back({double(k) * step, formatFixed(double(k) * step, decimals)});
    return axis;
}

std::string formatPowerMultiple(int mantissa, int exponent)
{
    if (exponent >= -4 && exponent <= 6)
        return formatFixed(mantissa * std::pow(10.0, exponent), std::max(0, -exponent));
    return std::to_string(mantissa) + "e" + std::to_string(exponent);
}

// Labelled ticks at powers of ten; over narrower ranges also at 2 and 5 times
// them, or at every multiple, so that more than one value is named. As on the
// linear axis the range widens to the nearest labelled ticks.
Axis logAxis(double min, double max)
{
    double lmin = std::log10(min), lmax = std::log10(max);
    if (!(lmax - lmin > 1e-9)) { // a single value: a factor of 1.4 either side
        lmin -= 0.15;
        lmax += 0.15;
    }
    const double pad = (lmax - lmin) * 0.04;
    lmin -= pad;
    lmax += pad;
    const double span = lmax - lmin;
    const int first = int(std::floor(lmin)), last = int(std::ceil(lmax));
    const int decades = last - first;
    const int every = std::max(1, decades / 10); // at most about ten labelled decades
    const bool minors = decades <= 6;
    const auto labelled = [&](int m, int e) {
        if (m == 1)
            return (e - first) % every == 0;
        return span <= 1.0 || (span <= 2.5 && (m == 2 || m == 5));
    };
    Axis axis;
    axis.log = true;
    axis.lo = first;
    axis.hi = last;
    if (minors) {
        for (int e = first; e <= last; ++e) {
            for (int m = 1; m <= 9; ++m) {
                const double at = e + std::log10(double(m));
                if (!labelled(m, e))
                    continue;
                if (at <= lmin + 1e-12)
                    axis.lo = std::max(axis.lo, at);
                if (at >= lmax - 1e-12)
                    axis.hi = std::min(axis.hi, at);
            }
        }
    }
    for (int e = first; e <= last; ++e) {
        for (int m = 1; m <= (minors ? 9 : 1); ++m) {
            const double at = e + std::log10(double(m));
            if (at < axis.lo - 1e-9 || at > axis.hi + 1e-9)
                continue;
            axis.ticks.push_back({at, labelled(m, e) ? formatPowerMultiple(m, e) : std::string()});
        }
    }
    return axis;
}

bool drawable(const PlotPoint& p, bool logX)
{
    return std::isfinite(p.x) && std::isfinite(p.y) && (!logX || p.x > 0.0);
}

Colour sanitised(const Colour& c)
{
    Colour out{};
    for (std::size_t k = 0; k < 3; ++k)
        out[k] = std::isfinite(c[k]) ? std::clamp(c[k], 0.0f, 1.0f) : 0.0f;
    return out;
}

std::string legendName(const std::string& name, std::size_t maxChars)
{
    return name.size() <= maxChars ? name : name.substr(0, maxChars - 3) + "...";
}

} // namespace

fur::Image plotSeries(const std::vector<PlotSeries>& series, const PlotAxes& axes, int width, int height)
{
    if (width < 1 || height < 1)
        throw fur::Error::at("plotSeries", "",
                             "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                 " is not at least 1x1");

    double xMin = INFINITY, xMax = -INFINITY, yMin = INFINITY, yMax = -INFINITY;
    for (const PlotSeries& s : series)
        for (const PlotPoint& p : s.points)
            if (drawable(p, axes.logX)) {
                xMin = std::min(xMin, p.x);
                xMax = std::max(xMax, p.x);
                yMin = std::min(yMin, p.y);
                yMax = std::max(yMax, p.y);
            }
    if (xMin > xMax) { // nothing to place: empty axes over a neutral range
        xMin = 1.0;
        xMax = 10.0;
        yMin = 0.0;
        yMax = 1.0;
    }
    const Axis xAxis = axes.logX ? logAxis(xMin, xMax) : linearAxis(xMin, xMax, std::max(2, width / 110));
    const Axis yAxis = linearAxis(yMin, yMax, std::max(2, height / 70));

    // Margins follow from what goes in them.
    const int lineHeight = textHeight(kTextScale);
    int yTickWidth = 0;
    for (const Tick& t : yAxis.ticks)
        yTickWidth = std::max(yTickWidth, textWidth(t.label, kTextScale));
    // The legend may take up to a third of the width; longer names are cut.
    const int legendChars = (width / 3 - 6 * kGap - kSwatch) / ((kGlyphWidth + 1) * kTextScale);
    const std::size_t maxLegendChars = std::size_t(std::clamp(legendChars, 4, int(kMaxLegendChars)));
    int legendNameWidth = 0;
    bool anyLegend = false;
    for (const PlotSeries& s : series)
        if (!s.name.empty()) {
            anyLegend = true;
            legendNameWidth =
                std::max(legendNameWidth, textWidth(legendName(s.name, maxLegendChars), kTextScale));
        }
    const int left =
        2 * kGap + (axes.yLabel.empty() ? 0 : lineHeight + kGap) + yTickWidth + kGap + kTickLength;
    const int right = anyLegend ? 3 * kGap + kSwatch + kGap + legendNameWidth + 2 * kGap : 4 * kGap;
    const int top = axes.title.empty() ? 3 * kGap : 2 * kGap + textHeight(kTitleScale) + 2 * kGap;
    const int bottom =
        kTickLength + kGap + lineHeight + kGap + (axes.xLabel.empty() ? 0 : lineHeight + kGap) + kGap;
    const int plotW = std::max(1, width - left - right), plotH = std::max(1, height - top - bottom);
    const auto toX = [&](double axisValue) {
        return left + (axisValue - xAxis.lo) / (xAxis.hi - xAxis.lo) * plotW;
    };
    const auto toY = [&](double value) {
        return top + plotH - (value - yAxis.lo) / (yAxis.hi - yAxis.lo) * plotH;
    };

    Canvas canvas(width, height);

    // Grid, frame and ticks.
    for (const Tick& t : xAxis.ticks) {
        const int x = int(std::lround(toX(t.at)));
        if (!t.label.empty())
            canvas.fillRect(x, top, x + 1, top + plotH, kGrid);
        const int length = t.label.empty() ? kTickLength / 2 : kTickLength;
        canvas.fillRect(x, top + plotH, x + 1, top + plotH + length, kFrame);
    }
    for (const Tick& t : yAxis.ticks) {
        const int y = int(std::lround(toY(t.at)));
        canvas.fillRect(left, y, left + plotW, y + 1, kGrid);
        canvas.fillRect(left - kTickLength, y, left, y + 1, kFrame);
    }
    canvas.fillRect(left, top, left + plotW, top + 1, kFrame);
    canvas.fillRect(left, top + plotH, left + plotW + 1, top + plotH + 1, kFrame);
    canvas.fillRect(left, top, left + 1, top + plotH, kFrame);
    canvas.fillRect(left + plotW, top, left + plotW + 1, top + plotH, kFrame);

    // Tick labels; on a crowded x axis a label that would touch the previous one is left out.
    const int xLabelTop = top + plotH + kTickLength + kGap;
    int previousEnd = std::numeric_limits<int>::min() / 2;
    for (const Tick& t : xAxis.ticks) {
        if (t.label.empty())
            continue;
        const int w = textWidth(t.label, kTextScale);
        const int x = int(std::lround(toX(t.at))) - w / 2;
        if (x < previousEnd + kGap)
            continue;
        canvas.text(x, xLabelTop, t.label, kTextScale, kInk);
        previousEnd = x + w;
    }
    for (const Tick& t : yAxis.ticks) {
        const int w = textWidth(t.label, kTextScale);
        canvas.text(left - kTickLength - kGap - w, int(std::lround(toY(t.at))) - lineHeight / 2, t.label,
                    kTextScale, kInk);
    }

    // Title and axis labels.
    if (!axes.title.empty())
        canvas.text((width - textWidth(axes.title, kTitleScale)) / 2, 2 * kGap, axes.title, kTitleScale,
                    kInk);
    if (!axes.xLabel.empty())
        canvas.text(left + (plotW - textWidth(axes.xLabel, kTextScale)) / 2, xLabelTop + lineHeight + kGap,
                    axes.xLabel, kTextScale, kInk);
    if (!axes.yLabel.empty())
        canvas.textUp(2 * kGap, top + (plotH - textWidth(axes.yLabel, kTextScale)) / 2, axes.yLabel,
                      kTextScale, kInk);

    // Data: every line first, then markers, then labels, so that nothing
    // drawn later hides a marker or a label.
    const auto place = [&](const PlotPoint& p) {
        return std::pair<double, double>{toX(axes.logX ? std::log10(p.x) : p.x), toY(p.y)};
    };
    for (const PlotSeries& s : series) {
        if (!s.connect)
            continue;
        const Colour c = sanitised(s.colour);
        const PlotPoint* previous = nullptr;
        for (const PlotPoint& p : s.points) {
            if (!drawable(p, axes.logX))
                continue;
            if (previous) {
                const auto [x0, y0] = place(*previous);
                const auto [x1, y1] = place(p);
                canvas.line(x0, y0, x1, y1, kLineWidth, c);
            }
            previous = &p;
        }
    }
    for (const PlotSeries& s : series) {
        const Colour c = sanitised(s.colour);
        for (const PlotPoint& p : s.points) {
            if (!drawable(p, axes.logX))
                continue;
            const auto [x, y] = place(p);
            canvas.disc(x, y, kMarkerRadius + 1.5, kWhite);
            canvas.disc(x, y, kMarkerRadius, c);
        }
    }
    for (const PlotSeries& s : series) {
        const Colour c = sanitised(s.colour);
        const Colour dark{c[0] * 0.6f, c[1] * 0.6f, c[2] * 0.6f}; // a label reads better darker than its line
        for (const PlotPoint& p : s.points) {
            if (p.label.empty() || !drawable(p, axes.logX))
                continue;
            const auto [x, y] = place(p);
            const int w = textWidth(p.label, kTextScale);
            int lx = int(std::lround(x + kMarkerRadius + 4.0));
            if (lx + w > left + plotW - 2)
                lx = int(std::lround(x - kMarkerRadius - 4.0)) - w;
            const int ly = std::max(top + 2, int(std::lround(y - kMarkerRadius)) - lineHeight);
            canvas.haloText(lx, ly, p.label, kTextScale, dark);
        }
    }

    // Legend, beside the plot so that it never covers data.
    const int legendX = left + plotW + 3 * kGap;
    int rowY = top + kGap;
    for (const PlotSeries& s : series) {
        if (s.name.empty())
            continue;
        if (rowY + lineHeight > height)
            break;
        const Colour c = sanitised(s.colour);
        const double midY = rowY + lineHeight / 2.0;
        if (s.connect)
            canvas.line(legendX, midY, legendX + kSwatch, midY, kLineWidth, c);
        canvas.disc(legendX + kSwatch / 2.0, midY, kMarkerRadius, c);
        canvas.text(legendX + kSwatch + kGap, rowY, legendName(s.name, maxLegendChars), kTextScale, kInk);
        rowY += lineHeight + kGap + 2;
    }
    return canvas.take();
}

} // namespace furcli
