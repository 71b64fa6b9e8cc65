#include "render/coverage_lines.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

namespace fur {

namespace {

// A float plane of what the lines average (the mask's red, or a shaped
// strand's coverage over the height), wrapping.
struct Plane {
    int width = 1, height = 1;
    std::vector<float> values{1.0f};

    float texel(int x, int y) const
    {
        x = ((x % width) + width) % width;
        y = ((y % height) + height) % height;
        return values[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
};

// What a texel of red r and green g gives the fur's coverage at height h
// (docs/strand-shape.md): fur.frag's shapedStrand at footprint 0, times the
// share of the surface its clump still covers there. A clump's strands meet
// towards its centre, its cross-section squeezed by 1 - clumping h on each
// axis: the strands keep their coverage inside it, so over the surface the
// mean falls as the squeeze squared (where a path crosses them is the
// curl's and the clumps' place, which the lines' means blur over).
float shapedCoverage(const StrandSettings& shape, float r, float g, double h)
{
    const double end = 1.0 - shape.lengthVariation * g;
    if (h >= end)
        return 0.0f;
    const double squeeze = std::max(1.0 - shape.clumping * h, 0.05);
    const double clumpShare = squeeze * squeeze;
    const double thickness = shape.rootThickness + (shape.tipThickness - shape.rootThickness) * (h / end);
    const double threshold = 1.0 - thickness;
    if (threshold <= 0.0)
        return float(r * clumpShare);
    const double w = 1.0 / 64.0;
    const double x = std::clamp((r - (threshold - w)) / (2.0 * w), 0.0, 1.0);
    return float(r * x * x * (3.0 - 2.0 * x) * clumpShare);
}

float stored8(const Image& mask, int x, int y, int c)
{
    const float v = mask.at(x, y, std::min(c, mask.channels - 1));
    return mask.highDynamicRange ? std::clamp(v, 0.0f, 1.0f)
                                 : std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
}

// The plane the lines are made from, and in `profile` (kCoverageShapeHeights
// values, all 1 to begin with) the shaped coverage's height profile.
Plane maskCoverage(const Image& mask, const StrandSettings* shape, std::vector<float>& profile)
{
    Plane p;
    if (mask.empty())
        return p;
    std::vector<double> sums(std::size_t(kCoverageShapeHeights), 0.0);
    p.width = mask.width;
    p.height = mask.height;
    p.values.resize(std::size_t(p.width) * std::size_t(p.height));
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            const float r = stored8(mask, x, y, 0);
            float v = r;
            if (shape) {
                // A one-channel mask reads (r, r, r, 1), as the GPU's swizzle does.
                const float g = stored8(mask, x, y, 1);
                double sum = 0.0;
                for (int k = 0; k < kCoverageShapeHeights; ++k) {
                    const double c = shapedCoverage(*shape, r, g, (k + 0.5) / kCoverageShapeHeights);
                    sums[std::size_t(k)] += c;
                    sum += c;
                }
                v = float(sum / kCoverageShapeHeights);
            }
            p.values[std::size_t(y) * std::size_t(p.width) + std::size_t(x)] = v;
        }
    double mean = 0.0;
    for (double s : sums)
        mean += s / kCoverageShapeHeights;
    if (shape && mean > 0.0)
        for (int k = 0; k < kCoverageShapeHeights; ++k)
            profile[std::size_t(k)] = float(sums[std::size_t(k)] / mean);
    // Halved by 2 x 2 boxes (an odd side's last texel twice) to the largest size kept.
    while (p.width > CoverageLines::kMaxSize || p.height > CoverageLines::kMaxSize) {
        Plane half;
        half.width = std::max(1, (p.width + 1) / 2);
        half.height = std::max(1, (p.height + 1) / 2);
        half.values.resize(std::size_t(half.width) * std::size_t(half.height));
        for (int y = 0; y < half.height; ++y)
            for (int x = 0; x < half.width; ++x) {
                const int x1 = std::min(2 * x + 1, p.width - 1), y1 = std::min(2 * y + 1, p.height - 1);
                half.values[std::size_t(y) * std::size_t(half.width) + std::size_t(x)] =
                    0.25f *
                    (p.texel(2 * x, 2 * y) + p.texel(x1, 2 * y) + p.texel(2 * x, y1) + p.texel(x1, y1));
            }
        p = std::move(half);
    }
    return p;
}

std::uint8_t stored(float v)
{
    return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// The mean of `level` read bilinear at (x, y) + offset and (x, y) - offset
// for every texel: the offset is the same for all of them, so its texel
// steps and weights are found once.
void averagePair(const Plane& level, double ox, double oy, Plane& out)
{
    const int w = level.width, h = level.height;
    struct Tap {
        std::vector<int> x0, x1, y0, y1; // wrapped columns and rows
        float ax = 0.0f, ay = 0.0f;
    };
    const auto tapAt = [&](double dx, double dy) {
        // Texel x + 0.5 + dx sits between columns floor(x + dx) and one after.
        Tap t;
        const double fx = std::floor(dx), fy = std::floor(dy);
        t.ax = float(dx - fx);
        t.ay = float(dy - fy);
        t.x0.resize(std::size_t(w));
        t.x1.resize(std::size_t(w));
        t.y0.resize(std::size_t(h));
        t.y1.resize(std::size_t(h));
        const auto wrap = [](long long v, int n) { return int(((v % n) + n) % n); };
        for (int x = 0; x < w; ++x) {
            t.x0[std::size_t(x)] = wrap(x + (long long)fx, w);
            t.x1[std::size_t(x)] = wrap(x + (long long)fx + 1, w);
        }
        for (int y = 0; y < h; ++y) {
            t.y0[std::size_t(y)] = wrap(y + (long long)fy, h);
            t.y1[std::size_t(y)] = wrap(y + (long long)fy + 1, h);
        }
        return t;
    };
    const Tap taps[2] = {tapAt(ox, oy), tapAt(-ox, -oy)};
    const float* v = level.values.data();
    for (int y = 0; y < h; ++y) {
        float* row = out.values.data() + std::size_t(y) * std::size_t(w);
        for (int x = 0; x < w; ++x) {
            float sum = 0.0f;
            for (const Tap& t : taps) {
                const float* r0 = v + std::size_t(t.y0[std::size_t(y)]) * std::size_t(w);
                const float* r1 = v + std::size_t(t.y1[std::size_t(y)]) * std::size_t(w);
                const int x0 = t.x0[std::size_t(x)], x1 = t.x1[std::size_t(x)];
                const float top = r0[x0] + (r0[x1] - r0[x0]) * t.ax;
                const float bottom = r1[x0] + (r1[x1] - r1[x0]) * t.ax;
                sum += top + (bottom - top) * t.ay;
            }
            row[x] = 0.5f * sum;
        }
    }
}

} // namespace

CoverageLines coverageLines(const Image& mask, const StrandSettings* shape)
{
    CoverageLines out;
    out.heightProfile.assign(std::size_t(kCoverageShapeHeights), 1.0f);
    const Plane red = maskCoverage(mask, shape, out.heightProfile);
    out.width = red.width;
    out.height = red.height;
    const std::size_t plane = std::size_t(out.width) * std::size_t(out.height);
    out.texels.resize(plane * CoverageLines::kDirections * CoverageLines::kLevels);
    const auto direction = [&](int d) {
        const double angle = std::numbers::pi * d / CoverageLines::kDirections;
        const double dx = std::cos(angle), dy = std::sin(angle);
        Plane level = red, next = red;
        for (int l = 0; l < CoverageLines::kLevels; ++l) {
            if (l > 0) {
                // 2^l taps a texel apart, centred: two runs of 2^(l-1) centred 2^(l-2) either side.
                const double half = std::ldexp(1.0, l - 2);
                averagePair(level, dx * half, dy * half, next);
                std::swap(level, next);
            }
            std::uint8_t* slice =
                out.texels.data() + (std::size_t(d) * CoverageLines::kLevels + std::size_t(l)) * plane;
            for (std::size_t i = 0; i < plane; ++i)
                slice[i] = stored(level.values[i]);
        }
    };
    // The directions are independent: one thread takes the odd ones.
    std::thread odd([&] {
        for (int d = 1; d < CoverageLines::kDirections; d += 2)
            direction(d);
    });
    for (int d = 0; d < CoverageLines::kDirections; d += 2)
        direction(d);
    odd.join();
    return out;
}

} // namespace fur
