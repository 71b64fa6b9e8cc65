// Diffuse coat patterns: RGBA with alpha 1, coloured like the original demo's
// hand-painted textures (leopard rosettes, black-and-white cow, yellow chick,
// grey timber wolf, green moss). Every feature is sampled through periodic
// functions of the texel centre on the unit torus, so the patterns tile.

#include "texture/generators.hpp"
#include "texture/procedural_noise.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fur {

namespace {

using namespace noise;

GeneratorParam grainParam(double defaultValue)
{
    return numberParam("grain", defaultValue, 0, 0.5, "per-hair brightness variation");
}

// --- leopard ---------------------------------------------------------------

GeneratorInfo leopardInfo()
{
    GeneratorInfo info;
    info.name = "leopard";
    info.description =
        "Golden-tan coat with broken dark rosette rings around darker centres, and small spots";
    info.params = {
        numberParam("scale", 6, 2, 32, "rosettes across the texture (rounded to a whole number)"),
        numberParam("rosetteSize", 1, 0.4, 1.6, "rosette size relative to their spacing"),
        numberParam("ringWidth", 0.45, 0.1, 0.8, "ring thickness relative to the rosette radius"),
        numberParam("irregularity", 0.55, 0, 1, "how wobbly and broken the rings are"),
        numberParam("spots", 0.35, 0, 1, "share of the gaps between rosettes that hold a small spot"),
        numberParam("variation", 0.12, 0, 0.5, "large-scale tonal variation of the coat"),
        grainParam(0.14),
        colourParam("base", {0.82, 0.60, 0.30}, "coat colour"),
        colourParam("ring", {0.13, 0.09, 0.05}, "rosette rings and spots"),
        colourParam("centre", {0.68, 0.43, 0.18}, "inside the rosettes, a little darker than the coat"),
    };
    return info;
}

struct Rosette {
    float radius; // of the ring's centre line, in cell units
    float inverseRadiusSquared;
    float stretch;   // x / y aspect, so rosettes are not all round
    float midCosine; // cos(pi / gapCount): the closeness to a gap halfway between two
    float opening;   // 0: closed ring; towards 1: the pieces shrink to short blobs
    int gapCount;
    float gaps[5][2]; // unit gap directions
};

// Evenly spaced directions as rotations of a random one; literal cosines and
// sines rather than std::cos so the table is identical on every platform.
constexpr float kSpacing[3][5][2] = {
    {{1, 0}, {-0.5f, 0.8660254f}, {-0.5f, -0.8660254f}, {0, 0}, {0, 0}},
    {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {0, 0}},
    {{1, 0},
     {0.30901699f, 0.95105652f},
     {-0.80901699f, 0.58778525f},
     {-0.80901699f, -0.58778525f},
     {0.30901699f, -0.95105652f}},
};

constexpr float kMidCosine[3] = {0.5f, 0.70710678f, 0.80901699f};

std::vector<Rosette> makeRosettes(int count, std::uint64_t seed, float size, float irregularity)
{
    std::vector<Rosette> rosettes(std::size_t(count) * count);
    Random random(seed);
    for (Rosette& r : rosettes) {
        r.radius = size * random.uniform(0.27f, 0.37f);
        r.inverseRadiusSquared = 1.0f / (r.radius * r.radius);
        r.stretch = 1.0f + irregularity * random.uniform(-0.22f, 0.22f);
        r.gapCount = 3 + random.below(3);
        r.midCosine = kMidCosine[r.gapCount - 3];
        r.opening = irregularity * random.uniform(0.35f, 0.75f);
        float ax = 0.0f;
        float ay = 0.0f;
        randomUnitVector(random, ax, ay);
        const auto& spacing = kSpacing[r.gapCount - 3];
        for (int k = 0; k < r.gapCount; ++k) {
            r.gaps[k][0] = ax * spacing[k][0] - ay * spacing[k][1];
            r.gaps[k][1] = ax * spacing[k][1] + ay * spacing[k][0];
        }
    }
    return rosettes;
}

struct RosetteSample {
    float ring = 0.0f;
    float centre = 0.0f;
    float clearanceSquared = 1e9f; // (distance to the nearest rosette over its radius)²
};

// Ring pieces taper towards the gaps, so a ring reads as 3-5 curved dark
// blobs (the leopard's "C" marks) rather than a cut-up circle.
void addRosette(RosetteSample& out, const Rosette& r, float dx, float dy, float ringWidth, float edge)
{
    const float sx = dx * r.stretch;
    const float sy = dy / r.stretch;
    const float halfWidth = 0.5f * ringWidth * r.radius;
    const float outer = r.radius + halfWidth;
    const float d2 = sx * sx + sy * sy;
    out.clearanceSquared = std::min(out.clearanceSquared, d2 * r.inverseRadiusSquared);
    if (d2 >= (outer + edge) * (outer + edge))
        return;
    const float d = std::sqrt(d2);
    const float inner = r.radius - halfWidth;
    out.centre = std::max(out.centre, 1.0f - smoothstep(inner, inner + 2.0f * edge, d));
    if (d <= 0.0f)
        return;
    float taper = 1.0f;
    if (r.opening > 0.01f) {
        float closest = -1.0f;
        for (int k = 0; k < r.gapCount; ++k)
            closest = std::max(closest, (sx * r.gaps[k][0] + sy * r.gaps[k][1]) / d);
        // 0 halfway between two gaps, 1 in the middle of a gap.
        const float towardsGap = (closest - r.midCosine) / (1.0f - r.midCosine);
        taper = 1.0f - smoothstep(1.0f - r.opening, 1.0f - 0.3f * r.opening, towardsGap);
    }
    const float localHalf = halfWidth * taper * (2.0f - taper); // pieces stay thick, ends round off
    const float offCentre = std::abs(d - r.radius);
    // The last factor fades a vanishing piece out instead of leaving a hairline.
    const float band =
        (1.0f - smoothstep(localHalf - edge, localHalf + edge, offCentre)) * clamp01(localHalf / edge);
    out.ring = std::max(out.ring, band);
}

Image generateLeopard(const GeneratorInput& input)
{
    const int size = input.size();
    const int scale = input.count("scale");
    const float ringWidth = input.number("ringWidth");
    const float irregularity = input.number("irregularity");
    const float spots = input.number("spots");
    const float variation = input.number("variation");
    const float grain = input.number("grain");
    const Colour base = input.colour("base");
    const Colour ringColour = input.colour("ring");
    const Colour centreColour = input.colour("centre");
    const std::uint64_t seed = input.seed();

    const PeriodicCells cells(scale, deriveSeed(seed, 1), 0.6f);
    const std::vector<Rosette> rosettes =
        makeRosettes(scale, deriveSeed(seed, 2), input.number("rosetteSize"), irregularity);
    const PeriodicFbm warpX(scale * 2, scale * 2, 2, deriveSeed(seed, 3));
    const PeriodicFbm warpY(scale * 2, scale * 2, 2, deriveSeed(seed, 4));
    const PeriodicNoise thickness(scale * 5, scale * 5, deriveSeed(seed, 5));
    const PeriodicCells small(scale * 2, deriveSeed(seed, 6), 0.8f);
    const PeriodicFbm tone(2, 2, 3, deriveSeed(seed, 7));
    const std::uint64_t grainSeed = deriveSeed(seed, 8);
    const float warpAmount = 0.12f * irregularity / float(scale);
    // Edge blur in cell units: about a texel, never less than a 256² texel.
    const float edge = std::max(0.5f * float(scale) / float(size), 0.012f);

    // Small solid spots fill the coat between rosettes, as on a real leopard.
    // Whether a spot shows is decided at its centre, so a spot near a rosette
    // is dropped whole instead of being cut into a crescent.
    std::vector<float> spotRadius(std::size_t(small.period()) * small.period(), 0.0f);
    for (int cy = 0; cy < small.period(); ++cy) {
        for (int cx = 0; cx < small.period(); ++cx) {
            const PeriodicCells::Feature& f = small.feature(cx, cy);
            if (unitFloat(f.id) >= spots)
                continue;
            const float su = (float(cx) + f.x) / float(small.period());
            const float sv = (float(cy) + f.y) / float(small.period());
            RosetteSample probe;
            cells.forEachNeighbour(su, sv, [&](float dx, float dy, const PeriodicCells::Feature& g) {
                addRosette(probe, rosettes[g.index], dx, dy, ringWidth, edge);
            });
            if (std::sqrt(probe.clearanceSquared) > 1.3f * (1.0f + 0.5f * ringWidth))
                spotRadius[f.index] = 0.13f + 0.13f * unitFloat(splitmix64(f.id));
        }
    }

    Image image(size, size, 4);
    Row warpXRow(size), warpYRow(size), thicknessRow(size), toneRow(size);
    for (int y = 0; y < size; ++y) {
        const float v = texelCentre(y, size);
        warpX.sampleRow(v, size, warpXRow.data());
        warpY.sampleRow(v, size, warpYRow.data());
        thickness.sampleRow(v, size, thicknessRow.data());
        tone.sampleRow(v, size, toneRow.data());
        for (int x = 0; x < size; ++x) {
            const float u = texelCentre(x, size);
            const float wu = u + warpAmount * warpXRow[x];
            const float wv = v + warpAmount * warpYRow[x];
            const float width = ringWidth * (1.0f + 0.5f * irregularity * thicknessRow[x]);

            RosetteSample rosette;
            cells.forEachNeighbour(wu, wv, [&](float dx, float dy, const PeriodicCells::Feature& f) {
                addRosette(rosette, rosettes[f.index], dx, dy, width, edge);
            });

            const PeriodicCells::Nearest n = small.nearest(wu, wv);
            const float radius = spotRadius[n.index];
            const float spot =
                radius > 0.0f ? 1.0f - smoothstep(radius - 2.0f * edge, radius + 2.0f * edge, n.f1) : 0.0f;

            Colour c = scaled(base, 1.0f + variation * toneRow[x]);
            c = mix(c, centreColour, rosette.centre);
            c = mix(c, ringColour, std::max(rosette.ring, spot));
            setRgb(image, x, y, scaled(c, hairGrain(grainSeed, x, y, grain)));
        }
    }
    return image;
}

// --- cow -------------------------------------------------------------------

GeneratorInfo cowInfo()
{
    GeneratorInfo info;
    info.name = "cow";
    info.description = "Irregular black patches on a white coat";
    info.params = {
        numberParam("scale", 3, 1, 16, "patch frequency across the texture (rounded to a whole number)"),
        numberParam("coverage", 0.42, 0.05, 0.95, "share of the coat that is black"),
        numberParam("raggedness", 0.5, 0, 1, "how frayed the patch outlines are"),
        numberParam("softness", 0.15, 0, 1, "how blurred the patch edges are"),
        numberParam("variation", 0.06, 0, 0.5, "large-scale tonal variation of the coat"),
        grainParam(0.1),
        colourParam("white", {0.93, 0.92, 0.89}, "light coat"),
        colourParam("black", {0.06, 0.055, 0.05}, "patches"),
    };
    return info;
}

Image generateCow(const GeneratorInput& input)
{
    const int size = input.size();
    const int scale = input.count("scale");
    const float raggedness = input.number("raggedness");
    const float softness = input.number("softness");
    const float variation = input.number("variation");
    const float grain = input.number("grain");
    const Colour white = input.colour("white");
    const Colour black = input.colour("black");
    const std::uint64_t seed = input.seed();

    const PeriodicFbm shape(scale, scale, 4, deriveSeed(seed, 1), 0.4f + 0.2f * raggedness);
    const PeriodicFbm warpX(scale * 2, scale * 2, 3, deriveSeed(seed, 2));
    const PeriodicFbm warpY(scale * 2, scale * 2, 3, deriveSeed(seed, 3));
    const PeriodicFbm tone(2, 2, 3, deriveSeed(seed, 4));
    const std::uint64_t grainSeed = deriveSeed(seed, 5);
    const float warpAmount = 0.2f * raggedness / float(scale);

    std::vector<float> field(std::size_t(size) * size);
    Row warpXRow(size), warpYRow(size);
    for (int y = 0; y < size; ++y) {
        const float v = texelCentre(y, size);
        warpX.sampleRow(v, size, warpXRow.data());
        warpY.sampleRow(v, size, warpYRow.data());
        for (int x = 0; x < size; ++x) {
            const float u = texelCentre(x, size);
            field[std::size_t(y) * size + x] =
                shape.sample(u + warpAmount * warpXRow[x], v + warpAmount * warpYRow[x]);
        }
    }
    // The threshold is the field's own quantile, so coverage means exactly the
    // black share whatever the seed's noise happens to look like.
    std::vector<float> sorted = field;
    const std::size_t rank =
        std::min(sorted.size() - 1, std::size_t((1.0f - input.number("coverage")) * sorted.size()));
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(rank), sorted.end());
    const float threshold = sorted[rank];
    const float edge = 0.002f + 0.025f * softness;

    Image image(size, size, 4);
    Row toneRow(size);
    for (int y = 0; y < size; ++y) {
        tone.sampleRow(texelCentre(y, size), size, toneRow.data());
        for (int x = 0; x < size; ++x) {
            const float patch =
                smoothstep(threshold - edge, threshold + edge, field[std::size_t(y) * size + x]);
            const Colour c = scaled(mix(white, black, patch), 1.0f + variation * toneRow[x]);
            setRgb(image, x, y, scaled(c, hairGrain(grainSeed, x, y, grain)));
        }
    }
    return image;
}

// --- wolf ------------------------------------------------------------------

GeneratorInfo wolfInfo()
{
    GeneratorInfo info;
    info.name = "wolf";
    info.description = "Timber-wolf grey-brown coat with darker guard-hair streaks and light tips";
    info.params = {
        numberParam("scale", 3, 1, 32, "grey/brown patches across the texture (rounded to a whole number)"),
        numberParam("streaks", 0.6, 0, 1, "amount of dark guard-hair streaks"),
        numberParam("streakLength", 6, 1, 16, "how much longer than wide a streak is"),
        numberParam("variation", 0.6, 0, 1, "how strongly grey and brown areas alternate"),
        grainParam(0.22),
        colourParam("grey", {0.60, 0.58, 0.55}, "main coat"),
        colourParam("brown", {0.54, 0.48, 0.40}, "warmer areas"),
        colourParam("guard", {0.18, 0.17, 0.16}, "dark guard hairs"),
        colourParam("light", {0.82, 0.80, 0.76}, "light hair tips"),
    };
    return info;
}

Image generateWolf(const GeneratorInput& input)
{
    const int size = input.size();
    const int scale = input.count("scale");
    const float streaks = input.number("streaks");
    const float variation = input.number("variation");
    const float grain = input.number("grain");
    const Colour grey = input.colour("grey");
    const Colour brown = input.colour("brown");
    const Colour guard = input.colour("guard");
    const Colour light = input.colour("light");
    const std::uint64_t seed = input.seed();

    // Streaks: many lattice cells across, few along, so the noise runs in strands.
    const int across = std::max(4, scale * 10);
    const int along = std::max(1, int(std::lround(float(across) / input.number("streakLength"))));
    const PeriodicFbm tone(scale, scale, 4, deriveSeed(seed, 1));
    const PeriodicFbm darkStreaks(across, along, 3, deriveSeed(seed, 2));
    const PeriodicFbm lightStreaks(across, along, 3, deriveSeed(seed, 3));
    const PeriodicFbm saddle(scale, scale, 2, deriveSeed(seed, 4));
    const std::uint64_t grainSeed = deriveSeed(seed, 5);

    Image image(size, size, 4);
    Row toneRow(size), darkRow(size), lightRow(size), saddleRow(size);
    for (int y = 0; y < size; ++y) {
        const float v = texelCentre(y, size);
        tone.sampleRow(v, size, toneRow.data());
        darkStreaks.sampleRow(v, size, darkRow.data());
        lightStreaks.sampleRow(v, size, lightRow.data());
        saddle.sampleRow(v, size, saddleRow.data());
        for (int x = 0; x < size; ++x) {
            Colour c = mix(grey, brown, clamp01(0.5f + variation * 1.2f * toneRow[x]));
            // Guard hairs gather where the darker "saddle" noise is high.
            const float darkAmount = streaks * (0.6f + 0.4f * smoothstep(-0.3f, 0.4f, saddleRow[x]));
            c = mix(c, guard, darkAmount * smoothstep(0.05f, 0.45f, darkRow[x]));
            c = mix(c, light, 0.7f * streaks * smoothstep(0.15f, 0.5f, lightRow[x]));
            setRgb(image, x, y, scaled(c, hairGrain(grainSeed, x, y, grain)));
        }
    }
    return image;
}

// --- chick -----------------------------------------------------------------

GeneratorInfo chickInfo()
{
    GeneratorInfo info;
    info.name = "chick";
    info.description = "Soft yellow down with gentle warm variation";
    info.params = {
        numberParam("scale", 4, 1, 16, "soft patches across the texture (rounded to a whole number)"),
        numberParam("variation", 0.45, 0, 1, "how much warmer patches show"),
        numberParam("brightness", 0.08, 0, 0.5, "gentle light and shade over the down"),
        grainParam(0.08),
        colourParam("yellow", {0.99, 0.87, 0.36}, "main down colour"),
        colourParam("warm", {0.97, 0.73, 0.24}, "warmer, more orange patches"),
    };
    return info;
}

Image generateChick(const GeneratorInput& input)
{
    const int size = input.size();
    const int scale = input.count("scale");
    const float variation = input.number("variation");
    const float brightness = input.number("brightness");
    const float grain = input.number("grain");
    const Colour yellow = input.colour("yellow");
    const Colour warm = input.colour("warm");
    const std::uint64_t seed = input.seed();

    const PeriodicFbm patches(scale, scale, 4, deriveSeed(seed, 1));
    const PeriodicFbm fluff(scale * 6, scale * 6, 2, deriveSeed(seed, 2));
    const std::uint64_t grainSeed = deriveSeed(seed, 3);

    Image image(size, size, 4);
    Row patchRow(size), fluffRow(size);
    for (int y = 0; y < size; ++y) {
        const float v = texelCentre(y, size);
        patches.sampleRow(v, size, patchRow.data());
        fluff.sampleRow(v, size, fluffRow.data());
        for (int x = 0; x < size; ++x) {
            const float warmth = variation * smoothstep(-0.1f, 0.5f, patchRow[x]);
            const Colour c = scaled(mix(yellow, warm, warmth), 1.0f + brightness * fluffRow[x]);
            setRgb(image, x, y, scaled(c, hairGrain(grainSeed, x, y, grain)));
        }
    }
    return image;
}

// --- moss ------------------------------------------------------------------

GeneratorInfo mossInfo()
{
    GeneratorInfo info;
    info.name = "moss";
    info.description = "Greens of moss clumps: dark hollows, lighter tops and yellow-green tips";
    info.params = {
        numberParam("scale", 20, 2, 128,
                    "clumps across the texture (rounded to a whole number); equal to a mossClumps mask's "
                    "clumps with the same seed, the light tops sit on the mask's clumps"),
        numberParam("clumpSize", 0.75, 0.2, 1.5, "clump radius relative to the clump spacing"),
        numberParam("variation", 0.5, 0, 1, "how strongly dark and light greens alternate in patches"),
        numberParam("tips", 0.4, 0, 1, "amount of yellow-green tips"),
        grainParam(0.4),
        colourParam("dark", {0.10, 0.20, 0.05}, "shaded hollows between clumps"),
        colourParam("light", {0.34, 0.52, 0.11}, "clump tops"),
        colourParam("tip", {0.60, 0.69, 0.21}, "young tips"),
    };
    return info;
}

Image generateMoss(const GeneratorInput& input)
{
    const int size = input.size();
    const int scale = input.count("scale");
    const float clumpSize = input.number("clumpSize");
    const float variation = input.number("variation");
    const float tips = input.number("tips");
    const float grain = input.number("grain");
    const Colour dark = input.colour("dark");
    const Colour light = input.colour("light");
    const Colour tip = input.colour("tip");
    const std::uint64_t seed = input.seed();

    // Heights without variation: tops are lit whatever their height in the mask.
    const MossClumps clumps(scale, seed, clumpSize, 0.0f);
    const int patchPeriod = std::max(1, scale / 6);
    const PeriodicFbm patches(patchPeriod, patchPeriod, 3, deriveSeed(seed, 12));
    const PeriodicFbm sprigs(scale * 4, scale * 4, 2, deriveSeed(seed, 13));
    const std::uint64_t grainSeed = deriveSeed(seed, 14);

    Image image(size, size, 4);
    Row patchRow(size), sprigRow(size);
    for (int y = 0; y < size; ++y) {
        const float v = texelCentre(y, size);
        patches.sampleRow(v, size, patchRow.data());
        sprigs.sampleRow(v, size, sprigRow.data());
        for (int x = 0; x < size; ++x) {
            const float u = texelCentre(x, size);
            const float height = clumps.height(u, v);
            const float patch = clamp01(0.5f + variation * patchRow[x]);
            Colour c = mix(dark, light, clamp01(height * (0.45f + 0.55f * patch)));
            c = mix(c, tip, tips * smoothstep(0.05f, 0.5f, sprigRow[x]) * height);
            setRgb(image, x, y, scaled(c, hairGrain(grainSeed, x, y, grain)));
        }
    }
    return image;
}

} // namespace

std::vector<GeneratorEntry> patternGeneratorEntries()
{
    // The original demo's order: Leopard, Cow, Chick, Timber Wolf, Moss.
    return {
        {leopardInfo(), &generateLeopard}, {cowInfo(), &generateCow},   {chickInfo(), &generateChick},
        {wolfInfo(), &generateWolf},       {mossInfo(), &generateMoss},
    };
}

} // namespace fur
