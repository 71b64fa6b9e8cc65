// Strand shape by hand-worked cases (docs/strand-shape.md): the reference's
// coverage of a shell fragment (white box: core/src/reference) for taper,
// length variation, density, curl and clumping, the strands generator's
// channels, and the preset's strand block.

#include "reference/reference_sampling.hpp"
#include "reference/reference_strands.hpp"

#include <fur/base/error.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/texture/texture_generator.hpp>

#include <glm/geometric.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

using testing::HasSubstr;

namespace {

// A mask of one value everywhere: (profile, random, id).
fur::Image constantMask(double r, double g, double b = 0.0)
{
    fur::Image mask(8, 8, 3);
    for (std::size_t i = 0; i < mask.pixels.size(); i += 3) {
        mask.pixels[i] = float(r);
        mask.pixels[i + 1] = float(g);
        mask.pixels[i + 2] = float(b);
    }
    mask.highDynamicRange = true;
    return mask;
}

// A mask of `size` texels with one bright texel at (x, y), dark elsewhere.
fur::Image dotMask(int size, int x, int y)
{
    fur::Image mask(size, size, 3);
    mask.at(x, y, 0) = 1.0f;
    mask.highDynamicRange = true;
    return mask;
}

// Where on a fine grid over the mask's tile the coverage at height h peaks.
glm::dvec2 peakOf(const fur::StrandSettings& shape, const fur::reference::Texture& mask, double h)
{
    glm::dvec2 best(0.0);
    double bestValue = -1.0;
    const int n = 256;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const glm::dvec2 uv((i + 0.5) / n, (j + 0.5) / n);
            const double v = fur::reference::shapedStrand(shape, mask, uv, h, 1.0);
            if (v > bestValue) {
                bestValue = v;
                best = uv;
            }
        }
    return best;
}

double smoothstep(double a, double b, double x)
{
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

} // namespace

TEST(StrandShape, TaperCoversLessOfTheProfileTowardsTheTip)
{
    // Thickness 1 at the root, 0.2 at the tip: the threshold 1 - thickness
    // is 0.8 h; a texel of profile 0.6 is covered at the root, half-way
    // through the band where the threshold is 0.6 (h = 0.75), and not at
    // all above. A pixel spanning 0.05 texels gets the narrowest band
    // (1/64); one spanning 2, a band of 0.5 either side.
    fur::StrandSettings shape;
    shape.tipThickness = 0.2;
    const fur::reference::Texture mask(constantMask(0.6, 0.0));
    const double r = double(0.6f);
    const auto at = [&](double h, double footprint = 0.05) {
        return fur::reference::shapedStrand(shape, mask, {0.3, 0.7}, h, footprint);
    };
    const double w = 1.0 / 64.0;
    EXPECT_NEAR(at(0.0), r * smoothstep(-w, w, r), 1e-12);
    EXPECT_NEAR(at(0.0), r, 1e-12);
    EXPECT_NEAR(at(0.75), r * smoothstep(0.6 - w, 0.6 + w, r), 1e-12);
    EXPECT_NEAR(at(0.75), 0.3, 1e-6); // the threshold is 0.6
    EXPECT_EQ(at(0.8), 0.0);
    EXPECT_EQ(at(0.9), 0.0);
    // A wider footprint widens the band, never moves the threshold.
    EXPECT_NEAR(at(0.75, 2.0), r * smoothstep(0.1, 1.1, r), 1e-12);
    EXPECT_NEAR(at(0.75, 2.0), 0.3, 1e-6);
    EXPECT_GT(at(0.8, 2.0), 0.1);
    // Where the thickness is 1 the whole profile counts, however wide the
    // band: a faint rim (0.1, under a band of 0.5) is the demo's alpha.
    const fur::reference::Texture faint(constantMask(0.1, 0.0));
    EXPECT_EQ(fur::reference::shapedStrand(shape, faint, {0.3, 0.7}, 0.0, 2.0), double(0.1f));
}

TEST(StrandShape, LengthVariationEndsEachStrandAtItsOwnHeight)
{
    // G = 0.5 and a variation of 0.6: the strand ends at 1 - 0.3 = 0.7.
    fur::StrandSettings shape;
    shape.lengthVariation = 0.6;
    const fur::reference::Texture mask(constantMask(0.8, 0.5));
    EXPECT_NEAR(fur::reference::shapedStrand(shape, mask, {0.5, 0.5}, 0.69, 1.0), 0.8, 1e-6);
    EXPECT_EQ(fur::reference::shapedStrand(shape, mask, {0.5, 0.5}, 0.7, 1.0), 0.0);
    // The taper runs over the strand's own length: at h = 0.35 (half of
    // 0.7) the thickness is half-way between root and tip.
    shape.tipThickness = 0.4; // threshold 0.6 at the tip, 0.3 half-way
    const fur::reference::Texture thin(constantMask(0.3, 0.5));
    EXPECT_NEAR(fur::reference::shapedStrand(shape, thin, {0.5, 0.5}, 0.35, 1.0), 0.3 * 0.5, 1e-6);
}

TEST(StrandShape, DensityTilesTheMaskFinerAndCurlAndClumpingMoveTheStrand)
{
    const fur::reference::Texture mask(dotMask(16, 4, 8)); // the texel centred at (4.5, 8.5) / 16
    const glm::dvec2 root(4.5 / 16.0, 8.5 / 16.0);
    fur::StrandSettings plain;
    EXPECT_NEAR(glm::length(peakOf(plain, mask, 0.5) - root), 0.0, 1.0 / 256.0);
    // Density 2: the dot repeats twice across the tile, at half the UV.
    fur::StrandSettings dense;
    dense.density = 2.0;
    const glm::dvec2 densePeak = peakOf(dense, mask, 0.0);
    EXPECT_NEAR(std::fmod(densePeak.x, 0.5), root.x / 2.0, 1.0 / 256.0);
    EXPECT_NEAR(std::fmod(densePeak.y, 0.5), root.y / 2.0, 1.0 / 256.0);
    // Curl of radius 3 texels, one turn over the length: a quarter of the
    // way up the section has gone a quarter round the circle, sqrt 2 radii
    // from the root; half-way, a diameter; at the top, back at the root.
    fur::StrandSettings curl;
    curl.curlRadius = 3.0;
    curl.curlTurns = 1.0;
    const double radius = 3.0 / 16.0;
    EXPECT_NEAR(glm::length(peakOf(curl, mask, 0.25) - root), radius * std::sqrt(2.0), 1.5 / 256.0);
    EXPECT_NEAR(glm::length(peakOf(curl, mask, 0.5) - root), 2.0 * radius, 1.5 / 256.0);
    EXPECT_NEAR(glm::length(peakOf(curl, mask, 0.0) - root), 0.0, 1.0 / 256.0);
    // Clumping in clumps of a quarter tile: at h = 0.5 the strand has gone
    // c h of the way from its root to its clump's centre C. Two strengths
    // give two points on one line through the root, and the C both imply
    // is the centre of a cell next to the root's (jittered in it).
    fur::StrandSettings strong, weak;
    strong.clumping = 0.8;
    weak.clumping = 0.4;
    strong.clumps = weak.clumps = 4.0;
    const glm::dvec2 fromStrong = (peakOf(strong, mask, 0.5) - 0.6 * root) / 0.4;
    const glm::dvec2 fromWeak = (peakOf(weak, mask, 0.5) - 0.8 * root) / 0.2;
    EXPECT_NEAR(glm::length(fromStrong - fromWeak), 0.0, 0.03);
    const glm::dvec2 rootCell = glm::floor(root * 4.0);
    bool atACentre = false;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const glm::dvec2 c =
                fur::reference::clumpCentre(strong, glm::ivec2(rootCell) + glm::ivec2(dx, dy)) / 4.0;
            atACentre = atACentre || glm::length(c - fromStrong) < 0.02;
        }
    EXPECT_TRUE(atACentre) << fromStrong.x << ", " << fromStrong.y;
    // A clump holds only its own strands: high up, at its centre the mask,
    // half-way to the next clump's centre nothing (the strands there have
    // drawn in towards either); at the root, the mask everywhere.
    fur::StrandSettings full;
    full.clumping = 1.0;
    full.clumps = 4.0;
    const fur::reference::Texture covered(constantMask(0.7, 0.0));
    const glm::dvec2 centre = fur::reference::clumpCentre(full, {1, 1}) / 4.0;
    const glm::dvec2 between = (centre + fur::reference::clumpCentre(full, {2, 1}) / 4.0) / 2.0;
    EXPECT_EQ(fur::reference::shapedStrand(full, covered, centre, 0.9, 0.05), double(0.7f));
    EXPECT_EQ(fur::reference::shapedStrand(full, covered, between, 0.9, 0.05), 0.0);
    EXPECT_EQ(fur::reference::shapedStrand(full, covered, between, 0.0, 0.05), double(0.7f));
}

// The normalised autocorrelation of a square image of side n along x (or
// y) at a lag of `lag` samples, wrapping round.
double autocorrelation(const std::vector<double>& image, int n, int lag, bool alongX)
{
    double mean = 0.0;
    for (const double v : image)
        mean += v;
    mean /= double(image.size());
    double variance = 0.0, sum = 0.0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double a = image[std::size_t(y * n + x)] - mean;
            const int x2 = alongX ? (x + lag) % n : x, y2 = alongX ? y : (y + lag) % n;
            sum += a * (image[std::size_t(y2 * n + x2)] - mean);
            variance += a * a;
        }
    return sum / variance;
}

TEST(StrandShape, ClumpsSitOnNoLatticeTheirCoverageHasNoPeakAtTheClumpSpacing)
{
    // 8 clumps across a tile sampled 256 x 256: the spacing is 32 samples.
    // High up (h = 0.7, clumping 1) each clump is its cell shrunk towards
    // its centre. On a lattice the coverage repeats every 32 samples (a
    // square of each cell: the control, 1 there); jittered centres leave
    // no secondary peak there along either axis.
    constexpr int n = 256, spacing = 32;
    std::vector<double> lattice(n * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            lattice[std::size_t(y * n + x)] =
                (x % spacing >= 10 && x % spacing < 22 && y % spacing >= 10 && y % spacing < 22) ? 0.7 : 0.0;
    EXPECT_GT(autocorrelation(lattice, n, spacing, true), 0.99);
    EXPECT_GT(autocorrelation(lattice, n, spacing, false), 0.99);

    const fur::reference::Texture covered(constantMask(0.7, 0.0));
    for (const int seed : {1, 7}) {
        SCOPED_TRACE(seed);
        fur::StrandSettings clumped;
        clumped.clumping = 1.0;
        clumped.clumps = 8.0;
        clumped.clumpSeed = seed;
        std::vector<double> coverage(n * n);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                coverage[std::size_t(y * n + x)] = fur::reference::shapedStrand(
                    clumped, covered, glm::dvec2((x + 0.5) / n, (y + 0.5) / n), 0.7, 0.05);
        for (const bool alongX : {true, false}) {
            const double atSpacing = autocorrelation(coverage, n, spacing, alongX);
            // The clumps themselves are ~10 samples wide: beyond that the
            // pattern decorrelates and stays low, spacing included.
            double around = 0.0;
            for (int lag = spacing - 8; lag <= spacing + 8; ++lag)
                if (lag != spacing)
                    around = std::max(around, std::abs(autocorrelation(coverage, n, lag, alongX)));
            std::cout << "[ measure  ] seed " << seed << (alongX ? " x" : " y")
                      << ": autocorrelation at the spacing " << atSpacing
                      << ", the largest within 8 samples of it " << around << "\n";
            EXPECT_LT(atSpacing, 0.2);
            EXPECT_LT(atSpacing, around + 0.1) << "no peak of its own at the spacing";
        }
    }
}

TEST(StrandShape, TheStrandsGeneratorGivesEachStrandItsOwnRandomValues)
{
    fur::GeneratorSpec spec{"strands", 7, 128, {{"uneven", 0.0}}, {}};
    const fur::Image mask =
        fur::loadSlot(fur::TextureSlot::fromGenerator(spec), fur::TextureUse::Strand, "", "/textures/alpha");
    ASSERT_EQ(mask.channels, 3);
    // As a length map or anything one channel: the red alone, as ever.
    const fur::Image red =
        fur::loadSlot(fur::TextureSlot::fromGenerator(spec), fur::TextureUse::Mask, "", "/textures/length");
    ASSERT_EQ(red.channels, 1);
    int strandTexels = 0, distinctG = 0;
    std::vector<bool> seen(256, false);
    for (int y = 0; y < mask.height; ++y)
        for (int x = 0; x < mask.width; ++x) {
            const float r = mask.at(x, y, 0), g = mask.at(x, y, 1), b = mask.at(x, y, 2);
            EXPECT_EQ(r, red.at(x, y));
            EXPECT_EQ(std::round(g * 255.0f), g * 255.0f); // 8-bit levels
            EXPECT_EQ(std::round(b * 255.0f), b * 255.0f);
            if (r == 0.0f)
                continue; // no strand here
            ++strandTexels;
            const int level = int(std::lround(g * 255.0f));
            if (!seen[std::size_t(level)]) {
                seen[std::size_t(level)] = true;
                ++distinctG;
            }
        }
    EXPECT_GT(strandTexels, 1000);
    EXPECT_GT(distinctG, 100); // spread over the levels, not one value
}

TEST(StrandShape, ThePresetsStrandBlockRoundTripsAndIsWrittenOnlyWhenSet)
{
    fur::Preset p = fur::defaultPreset();
    EXPECT_THAT(fur::presetToJson(p), testing::Not(HasSubstr("\"strand\"")));
    p.strand = {0.9, 0.25, 0.4, 2.0, 2.5, 1.5, 0.6, 12.0};
    const std::string text = fur::presetToJson(p);
    EXPECT_EQ(fur::parsePreset(text, "shaped.json"), p);
    // Values left out keep the demo's; out-of-range ones name the path.
    nlohmann::json doc = nlohmann::json::parse(fur::presetToJson(fur::defaultPreset()));
    doc["strand"] = {{"tipThickness", 0.3}};
    const fur::Preset partial = fur::parsePreset(doc.dump(), "partial.json");
    EXPECT_EQ(partial.strand.tipThickness, 0.3);
    EXPECT_EQ(partial.strand.rootThickness, 1.0);
    // "strand" is the alpha slot's channel: a length map has one.
    nlohmann::json lengthDoc = doc;
    lengthDoc["textures"]["length"] = {{"file", "len.png"}, {"channel", "strand"}};
    try {
        fur::parsePreset(lengthDoc.dump(), "length.json");
        FAIL() << "a strand channel on the length slot accepted";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("/textures/length/channel"));
    }
    doc["strand"] = {{"clumping", 1.5}};
    try {
        fur::parsePreset(doc.dump(), "bad.json");
        FAIL() << "clumping 1.5 accepted";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), testing::AllOf(HasSubstr("bad.json"), HasSubstr("/strand/clumping")));
    }
}
