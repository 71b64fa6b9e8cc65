#pragma once
// Private building blocks of the texture generators: a seeded integer hash and
// noise functions that are periodic on the unit torus, so whatever is built
// from them tiles.
//
// Determinism across machines and standard libraries is the point: only
// integer hashing and + - * / floor sqrt (all exactly specified by IEEE 754)
// are used. No std:: random distributions (their algorithms differ between
// libstdc++, libc++ and MSVC) and no sin/cos/exp/pow (their last bits differ
// between libms).

#include <cmath>
#include <cstdint>
#include <vector>

namespace fur::noise {

constexpr std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// An independent stream for each part of a generator, from one user seed.
constexpr std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream)
{
    return splitmix64(seed ^ splitmix64(stream + 0x632BE59BD9B4E019ull));
}

constexpr std::uint64_t hash2(std::uint64_t seed, std::uint32_t x, std::uint32_t y)
{
    return splitmix64(seed ^ splitmix64((std::uint64_t(x) << 32) | y));
}

// The top 24 bits: exactly representable, uniform in [0, 1).
constexpr float unitFloat(std::uint64_t h)
{
    return float(h >> 40) * (1.0f / 16777216.0f);
}

// A splitmix64 sequence: the same numbers on every platform.
class Random {
public:
    explicit Random(std::uint64_t seed) : m_state(seed) {}
    std::uint64_t next()
    {
        m_state += 0x9E3779B97F4A7C15ull;
        std::uint64_t z = m_state;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    float uniform() { return unitFloat(next()); }
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
    // In [0, n) for n >= 1, by multiply-shift (no modulo bias worth the name).
    int below(int n) { return int(((next() >> 32) * std::uint64_t(n)) >> 32); }

private:
    std::uint64_t m_state;
};

// A uniformly distributed direction by rejection sampling in the unit disc:
// only sqrt, so no sin/cos whose last bits vary by libm.
inline void randomUnitVector(Random& random, float& x, float& y)
{
    float lengthSquared = 0.0f;
    do {
        x = random.uniform(-1.0f, 1.0f);
        y = random.uniform(-1.0f, 1.0f);
        lengthSquared = x * x + y * y;
    } while (lengthSquared > 1.0f || lengthSquared < 1e-4f);
    const float inverseLength = 1.0f / std::sqrt(lengthSquared);
    x *= inverseLength;
    y *= inverseLength;
}

// Texel i of a size-wide texture samples the torus at its centre, so texel
// 0 and texel size-1 are neighbours exactly as any other two are.
inline float texelCentre(int i, int size)
{
    return (float(i) + 0.5f) / float(size);
}

inline int wrapIndex(int i, int period)
{
    if (unsigned(i) < unsigned(period))
        return i;
    const int r = i % period;
    return r < 0 ? r + period : r;
}

// std::floor without SSE4.1 is a long instruction sequence; this is exact for
// every value a texture coordinate times a period can take.
inline int floorToInt(float x)
{
    const int i = int(x);
    return x < float(i) ? i - 1 : i;
}

inline float clamp01(float x)
{
    return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}

inline float lerp(float a, float b, float t)
{
    return a + (b - a) * t;
}

inline float smoothstep(float edge0, float edge1, float x)
{
    const float t = clamp01((x - edge0) / (edge1 - edge0));
    return t * t * (3.0f - 2.0f * t);
}

// Per-texel white noise in [0, 1); tiles because texel indices wrap themselves.
inline float texelNoise(std::uint64_t seed, int x, int y)
{
    return unitFloat(hash2(seed, std::uint32_t(x), std::uint32_t(y)));
}

// One texture row of a field, refilled per row by the row samplers below.
struct Row {
    explicit Row(int size) : values(static_cast<std::size_t>(size)) {}
    float operator[](int x) const { return values[std::size_t(x)]; }
    float* data() { return values.data(); }
    std::vector<float> values;
};

// Gradient (Perlin-style) noise with periodX x periodY lattice cells over the
// unit square; different periods give stretched, streaky noise. Result in [-1, 1].
class PeriodicNoise {
public:
    PeriodicNoise(int periodX, int periodY, std::uint64_t seed);
    float sample(float u, float v) const;
    // row[x] += weight * sample at texel centre x of a `size`-wide row at height v:
    // the same field, with the per-row work done once (the generators' hot path).
    void addRow(float v, int size, float weight, float* row) const;
    // Overwrites row[0..size) with the texel-centre samples of the row at height v.
    void sampleRow(float v, int size, float* row) const;

private:
    int m_periodX;
    int m_periodY;
    std::vector<float> m_gradients; // unit vectors, x then y, row-major lattice
};

// Octaves of PeriodicNoise, each twice the lattice frequency of the one before
// (so still periodic); result in [-1, 1], normalised by the summed amplitudes.
class PeriodicFbm {
public:
    PeriodicFbm(int periodX, int periodY, int octaves, std::uint64_t seed, float gain = 0.5f);
    float sample(float u, float v) const;
    // Overwrites row[0..size) with the texel-centre samples of the row at height v.
    void sampleRow(float v, int size, float* row) const;

private:
    std::vector<PeriodicNoise> m_octaves;
    std::vector<float> m_amplitudes;
};

// One jittered feature point per cell of a period x period grid on the torus:
// Worley / cellular noise, with every distance in cell units.
class PeriodicCells {
public:
    struct Feature {
        float x; // position within the cell, [0, 1)
        float y;
        std::uint64_t id;    // a hash unique to the cell, for per-feature randomness
        std::uint32_t index; // the cell's row-major index, for per-feature tables
    };
    struct Nearest {
        float f1; // distance to the nearest feature
        float f2; // distance to the second nearest
        float dx; // offset from the sample to the nearest feature
        float dy;
        std::uint64_t id;
        std::uint32_t index;
    };

    // jitter 1: anywhere in the cell; 0: the cell centre.
    PeriodicCells(int period, std::uint64_t seed, float jitter = 1.0f);

    int period() const { return m_period; }
    const Feature& feature(int cellX, int cellY) const
    {
        return m_features[std::size_t(wrapIndex(cellY, m_period)) * m_period + wrapIndex(cellX, m_period)];
    }
    Nearest nearest(float u, float v) const;

    // Calls visit(dx, dy, feature) for the features of the 3x3 cells around
    // (u, v); dx, dy run from the sample to the feature, in cell units.
    template <class Visit> void forEachNeighbour(float u, float v, Visit&& visit) const
    {
        const float px = u * float(m_period);
        const float py = v * float(m_period);
        const int cx = floorToInt(px);
        const int cy = floorToInt(py);
        // Wrapped once per axis rather than per neighbour: the modulo is the slow part.
        const int xs[3] = {wrapIndex(cx - 1, m_period), wrapIndex(cx, m_period), wrapIndex(cx + 1, m_period)};
        const int ys[3] = {wrapIndex(cy - 1, m_period), wrapIndex(cy, m_period), wrapIndex(cy + 1, m_period)};
        for (int oy = 0; oy < 3; ++oy) {
            const Feature* row = &m_features[std::size_t(ys[oy]) * m_period];
            for (int ox = 0; ox < 3; ++ox) {
                const Feature& f = row[xs[ox]];
                visit(float(cx + ox - 1) + f.x - px, float(cy + oy - 1) + f.y - py, f);
            }
        }
    }

private:
    int m_period;
    std::vector<Feature> m_features;
};

} // namespace fur::noise
