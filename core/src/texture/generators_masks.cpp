// Strand masks: what the alpha map of the original demo holds. A texel's
// value is how far up the shells its strand reaches (alpha is multiplied into
// every layer), so a lower value reads as a shorter strand. The strands
// generator adds the strand shape's channels (docs/strand-shape.md): green a
// random value per strand, blue another (k/255 both); red is as it always was.

#include "texture/generators.hpp"
#include "texture/procedural_noise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fur {

namespace {

using namespace noise;

constexpr double kPi = 3.14159265358979323846;

GeneratorInfo strandsInfo()
{
    GeneratorInfo info;
    info.name = "strands";
    info.use = TextureUse::Mask;
    info.description = "Round strand roots on a jittered grid; uneven gives each strand its own length";
    info.params = {
        numberParam("density", 0.55, 0.01, 1, "share of the skin covered by strand roots"),
        numberParam("strandRadius", 1.2, 0.75, 8, "strand root radius in texels"),
        numberParam("uneven", 1, 0, 1, "1: strands of random length (uneven strands); 0: all full length"),
        numberParam("softness", 0.5, 0, 1, "how gradually a strand fades towards its edge"),
        numberParam("jitter", 1, 0, 1, "0: strands on a regular grid; 1: anywhere in their grid cell"),
    };
    return info;
}

// Profile of a strand across its root: 1 inside, smooth fall to 0 at the rim.
float strandProfile(float distanceSquared, float radiusSquared, float softStartSquared)
{
    if (distanceSquared >= radiusSquared)
        return 0.0f;
    if (distanceSquared <= softStartSquared)
        return 1.0f;
    return 1.0f - smoothstep(softStartSquared, radiusSquared, distanceSquared);
}

Image generateStrands(const GeneratorInput& input)
{
    const int size = input.size();
    const float radius = input.number("strandRadius");
    const float uneven = input.number("uneven");
    const float softness = input.number("softness");
    const float jitter = input.number("jitter");

    // density is covered area, so the strand count follows from the root area;
    // a square grid of that many cells (at least 1, at most one per texel)
    // spreads them evenly over the torus.
    const double strands = input.number("density") * double(size) * size / (kPi * radius * radius);
    const int cells = std::clamp(int(std::lround(std::sqrt(strands))), 1, size);
    const float cellSize = float(size) / float(cells);

    Image image(size, size, 3);
    // Green and blue belong to the nearest strand over its whole reach, not
    // only where its profile is above 0: filtering at a rim then blends a
    // strand's values with its own, never with an empty 0.
    std::vector<float> nearest(std::size_t(size) * size, std::numeric_limits<float>::infinity());
    const float radiusSquared = radius * radius;
    const float softStart = radius * (1.0f - softness);
    const float softStartSquared = softStart * softStart;
    const int reach = int(std::ceil(radius));
    const std::uint64_t seed = deriveSeed(input.seed(), 1);

    for (int cy = 0; cy < cells; ++cy) {
        for (int cx = 0; cx < cells; ++cx) {
            const std::uint64_t h = hash2(seed, std::uint32_t(cx), std::uint32_t(cy));
            const float offsetX = 0.5f + jitter * (unitFloat(h) - 0.5f);
            const float offsetY = 0.5f + jitter * (unitFloat(splitmix64(h)) - 0.5f);
            // Uniform in [1 - uneven, 1]: even strands all reach the top shell.
            const float length = 1.0f - uneven * unitFloat(splitmix64(h ^ 0x5851F42D4C957F2Dull));
            // The strand's own random values, as 8-bit levels.
            const float random =
                std::round(255.0f * unitFloat(splitmix64(h ^ 0x2545F4914F6CDD1Dull))) / 255.0f;
            const float id = std::round(255.0f * unitFloat(splitmix64(h ^ 0x9E3779B97F4A7C15ull))) / 255.0f;
            const float centreX = (float(cx) + offsetX) * cellSize;
            const float centreY = (float(cy) + offsetY) * cellSize;
            const int x0 = int(std::floor(centreX)) - reach;
            const int y0 = int(std::floor(centreY)) - reach;
            for (int y = y0; y <= y0 + 2 * reach + 1; ++y) {
                const float dy = float(y) + 0.5f - centreY;
                const int wrappedY = wrapIndex(y, size);
                for (int x = x0; x <= x0 + 2 * reach + 1; ++x) {
                    const float dx = float(x) + 0.5f - centreX;
                    const float value =
                        length * strandProfile(dx * dx + dy * dy, radiusSquared, softStartSquared);
                    // Splatting with wrapped indices is what makes the mask
                    // tile; the strand that reaches highest owns the texel.
                    const int wrappedX = wrapIndex(x, size);
                    image.at(wrappedX, wrappedY, 0) = std::max(image.at(wrappedX, wrappedY, 0), value);
                    float& closest = nearest[std::size_t(wrappedY) * size + wrappedX];
                    if (dx * dx + dy * dy < closest) {
                        closest = dx * dx + dy * dy;
                        image.at(wrappedX, wrappedY, 1) = random;
                        image.at(wrappedX, wrappedY, 2) = id;
                    }
                }
            }
        }
    }
    return image;
}

GeneratorInfo mossClumpsInfo()
{
    GeneratorInfo info;
    info.name = "mossClumps";
    info.use = TextureUse::Mask;
    info.description = "Rounded moss clumps of varying height, gathered into patches, with fine strand grain";
    info.params = {
        numberParam("clumps", 20, 2, 128, "clumps across the texture (rounded to a whole number)"),
        numberParam("clumpSize", 0.75, 0.2, 1.5, "clump radius relative to the clump spacing"),
        numberParam("heightVariation", 0.5, 0, 1, "how much clump heights differ"),
        numberParam("clustering", 0.5, 0, 1, "how strongly clumps gather into patches with bare gaps"),
        numberParam("grain", 0.35, 0, 1, "fine per-strand variation inside a clump"),
    };
    return info;
}

Image generateMossClumps(const GeneratorInput& input)
{
    const int size = input.size();
    const int clumps = input.count("clumps");
    const float clumpSize = input.number("clumpSize");
    const float heightVariation = input.number("heightVariation");
    const float clustering = input.number("clustering");
    const float grain = input.number("grain");
    const std::uint64_t seed = input.seed();

    const MossClumps clumpField(clumps, seed, clumpSize, heightVariation);
    // Patches several clumps wide decide where moss grows at all.
    const int patchPeriod = std::max(1, clumps / 6);
    const PeriodicFbm patches(patchPeriod, patchPeriod, 3, deriveSeed(seed, 2));
    // Lumpy clump surfaces, finer than a clump.
    const PeriodicNoise lumps(clumps * 4, clumps * 4, deriveSeed(seed, 3));
    const std::uint64_t grainSeed = deriveSeed(seed, 4);

    Image image(size, size, 1);
    Row patchRow(size), lumpRow(size);
    for (int y = 0; y < size; ++y) {
        const float v = texelCentre(y, size);
        patches.sampleRow(v, size, patchRow.data());
        lumps.sampleRow(v, size, lumpRow.data());
        for (int x = 0; x < size; ++x) {
            const float u = texelCentre(x, size);
            const float dome = clumpField.height(u, v);
            const float patch = smoothstep(-0.25f, 0.25f, patchRow[x] + 0.35f * (1.0f - clustering));
            const float presence = lerp(1.0f, patch, clustering);
            const float lumpy = 0.92f + 0.08f * lumpRow[x];
            // Most sprigs reach near the clump's top, a few fall short.
            const float shortfall = texelNoise(grainSeed, x, y);
            const float strand = 1.0f - grain * shortfall * shortfall;
            image.at(x, y) = clamp01(dome * presence * lumpy * strand);
        }
    }
    return image;
}

} // namespace

MossClumps::MossClumps(int clumps, std::uint64_t seed, float clumpSize, float heightVariation)
    : m_cells(clumps, noise::deriveSeed(seed, 1), 0.9f)
{
    const int period = m_cells.period();
    m_inverseRadiusSquared.resize(std::size_t(period) * period);
    m_height.resize(m_inverseRadiusSquared.size());
    for (int y = 0; y < period; ++y) {
        for (int x = 0; x < period; ++x) {
            const noise::PeriodicCells::Feature& f = m_cells.feature(x, y);
            const float radius = clumpSize * (0.6f + 0.8f * noise::unitFloat(f.id));
            m_inverseRadiusSquared[f.index] = 1.0f / (radius * radius);
            m_height[f.index] = 1.0f - heightVariation * noise::unitFloat(noise::splitmix64(f.id));
        }
    }
}

float MossClumps::height(float u, float v) const
{
    // Overlapping domes, the tallest wins: neighbouring clumps merge instead of
    // being cut along Voronoi edges.
    float dome = 0.0f;
    m_cells.forEachNeighbour(u, v, [&](float dx, float dy, const noise::PeriodicCells::Feature& f) {
        const float d2 = (dx * dx + dy * dy) * m_inverseRadiusSquared[f.index];
        if (d2 >= 1.0f)
            return;
        // 1 - d^4: a flat, cushion-like top and a steep edge, as moss clumps grow.
        dome = std::max(dome, m_height[f.index] * (1.0f - d2 * d2));
    });
    return dome;
}

std::vector<GeneratorEntry> maskGeneratorEntries()
{
    return {
        {strandsInfo(), &generateStrands},
        {mossClumpsInfo(), &generateMossClumps},
    };
}

} // namespace fur
