#include "texture/procedural_noise.hpp"

#include <algorithm>

namespace fur::noise {

namespace {

// Quintic fade: continuous second derivative, so no creases at lattice lines.
float fade(float t)
{
    return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

// 2D gradient noise with unit gradients peaks at sqrt(1/2); this maps it to about [-1, 1].
constexpr float kGradientNoiseScale = 1.41421356f;

} // namespace

PeriodicNoise::PeriodicNoise(int periodX, int periodY, std::uint64_t seed)
    : m_periodX(std::max(1, periodX)), m_periodY(std::max(1, periodY))
{
    m_gradients.resize(std::size_t(m_periodX) * m_periodY * 2);
    Random random(seed);
    for (std::size_t i = 0; i < m_gradients.size(); i += 2)
        randomUnitVector(random, m_gradients[i], m_gradients[i + 1]);
}

float PeriodicNoise::sample(float u, float v) const
{
    const float px = u * float(m_periodX);
    const float py = v * float(m_periodY);
    int x0 = floorToInt(px);
    int y0 = floorToInt(py);
    const float tx = px - float(x0);
    const float ty = py - float(y0);
    // Samples almost always fall inside one period; the division of a general
    // wrap is only paid by the warped lookups that step outside it.
    if (unsigned(x0) >= unsigned(m_periodX))
        x0 = wrapIndex(x0, m_periodX);
    if (unsigned(y0) >= unsigned(m_periodY))
        y0 = wrapIndex(y0, m_periodY);
    const int x1 = x0 + 1 == m_periodX ? 0 : x0 + 1;
    const int y1 = y0 + 1 == m_periodY ? 0 : y0 + 1;

    auto corner = [&](int x, int y, float ox, float oy) {
        const float* g = &m_gradients[(std::size_t(y) * m_periodX + x) * 2];
        return g[0] * ox + g[1] * oy;
    };
    const float n00 = corner(x0, y0, tx, ty);
    const float n10 = corner(x1, y0, tx - 1.0f, ty);
    const float n01 = corner(x0, y1, tx, ty - 1.0f);
    const float n11 = corner(x1, y1, tx - 1.0f, ty - 1.0f);
    const float fx = fade(tx);
    const float fy = fade(ty);
    const float value = lerp(lerp(n00, n10, fx), lerp(n01, n11, fx), fy) * kGradientNoiseScale;
    return std::clamp(value, -1.0f, 1.0f);
}

void PeriodicNoise::addRow(float v, int size, float weight, float* row) const
{
    const float py = v * float(m_periodY);
    int y0 = floorToInt(py);
    const float ty = py - float(y0);
    y0 = wrapIndex(y0, m_periodY);
    const int y1 = y0 + 1 == m_periodY ? 0 : y0 + 1;
    const float* g0 = &m_gradients[std::size_t(y0) * m_periodX * 2];
    const float* g1 = &m_gradients[std::size_t(y1) * m_periodX * 2];
    const float fy = fade(ty);
    const float step = float(m_periodX) / float(size);
    const float scaledWeight = weight * kGradientNoiseScale;
    const float limit = std::abs(weight);

    // Along a row, v is fixed, so blending the two lattice rows first leaves a
    // left and a right corner value that are linear in tx: per texel only the
    // fade and one lerp remain, and the gradients are loaded once per cell.
    int x = 0;
    while (x < size) {
        const int cell = std::min(int((float(x) + 0.5f) * step), m_periodX - 1);
        const float cellEnd = float(cell + 1);
        int end = x + 1;
        while (end < size && (float(end) + 0.5f) * step < cellEnd)
            ++end;
        if (cell == m_periodX - 1)
            end = size;
        const int next = cell + 1 == m_periodX ? 0 : cell + 1;
        const float* a0 = &g0[2 * cell];
        const float* a1 = &g1[2 * cell];
        const float* b0 = &g0[2 * next];
        const float* b1 = &g1[2 * next];
        // Left corner: lerp over y of g.(tx, ty) and g.(tx, ty - 1); right: the same at tx - 1.
        const float leftSlope = lerp(a0[0], a1[0], fy);
        const float leftBase = lerp(a0[1] * ty, a1[1] * (ty - 1.0f), fy);
        const float rightSlope = lerp(b0[0], b1[0], fy);
        const float rightBase = lerp(b0[1] * ty, b1[1] * (ty - 1.0f), fy);
        for (; x < end; ++x) {
            const float tx = (float(x) + 0.5f) * step - float(cell);
            const float left = leftSlope * tx + leftBase;
            const float right = rightSlope * (tx - 1.0f) + rightBase;
            const float value = lerp(left, right, fade(tx)) * scaledWeight;
            row[x] += std::clamp(value, -limit, limit);
        }
    }
}

void PeriodicNoise::sampleRow(float v, int size, float* row) const
{
    std::fill(row, row + size, 0.0f);
    addRow(v, size, 1.0f, row);
}

PeriodicFbm::PeriodicFbm(int periodX, int periodY, int octaves, std::uint64_t seed, float gain)
{
    float amplitude = 1.0f;
    float total = 0.0f;
    for (int i = 0; i < std::max(1, octaves); ++i) {
        m_octaves.emplace_back(periodX << i, periodY << i, deriveSeed(seed, std::uint64_t(i)));
        m_amplitudes.push_back(amplitude);
        total += amplitude;
        amplitude *= gain;
    }
    for (float& a : m_amplitudes)
        a /= total;
}

float PeriodicFbm::sample(float u, float v) const
{
    float sum = 0.0f;
    for (std::size_t i = 0; i < m_octaves.size(); ++i)
        sum += m_octaves[i].sample(u, v) * m_amplitudes[i];
    return sum;
}

void PeriodicFbm::sampleRow(float v, int size, float* row) const
{
    std::fill(row, row + size, 0.0f);
    for (std::size_t i = 0; i < m_octaves.size(); ++i)
        m_octaves[i].addRow(v, size, m_amplitudes[i], row);
}

PeriodicCells::PeriodicCells(int period, std::uint64_t seed, float jitter) : m_period(std::max(1, period))
{
    m_features.resize(std::size_t(m_period) * m_period);
    const float margin = 0.5f * (1.0f - clamp01(jitter));
    for (int y = 0; y < m_period; ++y) {
        for (int x = 0; x < m_period; ++x) {
            const std::uint64_t id = hash2(seed, std::uint32_t(x), std::uint32_t(y));
            Feature& f = m_features[std::size_t(y) * m_period + x];
            f.x = margin + (1.0f - 2.0f * margin) * unitFloat(id);
            f.y = margin + (1.0f - 2.0f * margin) * unitFloat(splitmix64(id));
            f.id = splitmix64(id ^ 0xA0761D6478BD642Full);
            f.index = std::uint32_t(y * m_period + x);
        }
    }
}

PeriodicCells::Nearest PeriodicCells::nearest(float u, float v) const
{
    float best = 1e30f;
    float second = 1e30f;
    Nearest result{0.0f, 0.0f, 0.0f, 0.0f, 0, 0};
    forEachNeighbour(u, v, [&](float dx, float dy, const Feature& f) {
        const float d2 = dx * dx + dy * dy;
        if (d2 < best) {
            second = best;
            best = d2;
            result.dx = dx;
            result.dy = dy;
            result.id = f.id;
            result.index = f.index;
        } else if (d2 < second) {
            second = d2;
        }
    });
    result.f1 = std::sqrt(best);
    result.f2 = std::sqrt(second);
    return result;
}

} // namespace fur::noise
