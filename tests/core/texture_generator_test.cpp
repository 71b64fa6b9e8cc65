// The procedural textures of the built-in presets: registry, validation
// messages, determinism, 8-bit exactness, tiling, and that each default looks
// like the original demo's texture it stands in for.

#include <fur/base/error.hpp>
#include <fur/texture/texture_generator.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;

fur::GeneratorSpec spec(const std::string& name, int size = 256, std::uint64_t seed = 1)
{
    fur::GeneratorSpec s;
    s.name = name;
    s.size = size;
    s.seed = seed;
    return s;
}

std::string validationError(const fur::GeneratorSpec& s)
{
    try {
        fur::validateGeneratorSpec(s);
    } catch (const fur::Error& error) {
        return error.what();
    }
    return "no error";
}

std::vector<std::string> generatorNames()
{
    std::vector<std::string> names;
    for (const fur::GeneratorInfo& info : fur::textureGenerators())
        names.push_back(info.name);
    return names;
}

struct Mean {
    double r = 0, g = 0, b = 0;
};

Mean meanColour(const fur::Image& image)
{
    Mean m;
    const double n = double(image.width) * image.height;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            m.r += image.at(x, y, 0) / n;
            m.g += image.at(x, y, 1) / n;
            m.b += image.at(x, y, 2) / n;
        }
    }
    return m;
}

TEST(TextureGeneratorRegistry, ListsEveryGeneratorInAStableOrder)
{
    EXPECT_EQ(generatorNames(),
              (std::vector<std::string>{"leopard", "cow", "chick", "wolf", "moss", "strands", "mossClumps",
                                        "combed", "swirl", "parting"}));
    EXPECT_EQ(fur::findGenerator("strands")->use, fur::TextureUse::Mask);
    EXPECT_EQ(fur::findGenerator("mossClumps")->use, fur::TextureUse::Mask);
    EXPECT_EQ(fur::findGenerator("leopard")->use, fur::TextureUse::Diffuse);
    EXPECT_EQ(fur::findGenerator("nope"), nullptr);
    EXPECT_EQ(fur::findGenerator(""), nullptr);
}

TEST(TextureGeneratorRegistry, EveryParameterHasAValidRangeAndDefault)
{
    for (const fur::GeneratorInfo& info : fur::textureGenerators()) {
        EXPECT_FALSE(info.description.empty()) << info.name;
        std::set<std::string> names;
        for (const fur::GeneratorParam& p : info.params) {
            EXPECT_TRUE(names.insert(p.name).second) << info.name << ": duplicate " << p.name;
            EXPECT_FALSE(p.description.empty()) << info.name << "." << p.name;
            EXPECT_LT(p.minValue, p.maxValue) << info.name << "." << p.name;
            if (p.kind == fur::GeneratorParam::Kind::Number) {
                EXPECT_GE(p.defaultValue, p.minValue) << info.name << "." << p.name;
                EXPECT_LE(p.defaultValue, p.maxValue) << info.name << "." << p.name;
            } else {
                for (double c : p.defaultColour) {
                    EXPECT_GE(c, p.minValue) << info.name << "." << p.name;
                    EXPECT_LE(c, p.maxValue) << info.name << "." << p.name;
                }
            }
        }
        // Defaults written out explicitly validate and change nothing.
        fur::GeneratorSpec explicitSpec = spec(info.name, 32);
        for (const fur::GeneratorParam& p : info.params) {
            if (p.kind == fur::GeneratorParam::Kind::Number)
                explicitSpec.numbers[p.name] = p.defaultValue;
            else
                explicitSpec.colours[p.name] = p.defaultColour;
        }
        EXPECT_NO_THROW(fur::validateGeneratorSpec(explicitSpec)) << info.name;
        EXPECT_EQ(fur::generateTexture(explicitSpec).pixels, fur::generateTexture(spec(info.name, 32)).pixels)
            << info.name;
    }
}

TEST(TextureGeneratorValidation, MessagesNameGeneratorParameterAndRange)
{
    fur::GeneratorSpec s = spec("strands");
    s.numbers["density"] = 9;
    EXPECT_EQ(validationError(s), "generator 'strands': parameter 'density' = 9 is outside [0.01, 1]");

    s = spec("strands");
    s.numbers["density"] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THAT(validationError(s), HasSubstr("parameter 'density' = nan is outside [0.01, 1]"));

    s = spec("strands");
    s.numbers["thickness"] = 1;
    EXPECT_THAT(validationError(s), HasSubstr("generator 'strands': unknown parameter 'thickness'"));
    EXPECT_THAT(validationError(s), HasSubstr("density"));

    s = spec("leopard");
    s.colours["base"] = {0.5, 1.5, 0.5};
    EXPECT_EQ(validationError(s), "generator 'leopard': parameter 'base' green = 1.5 is outside [0, 1]");

    s = spec("leopard");
    s.numbers["base"] = 0.5;
    EXPECT_EQ(validationError(s), "generator 'leopard': parameter 'base' is a colour, not a number");

    s = spec("leopard");
    s.colours["scale"] = {1, 1, 1};
    EXPECT_EQ(validationError(s), "generator 'leopard': parameter 'scale' is a number, not a colour");

    s = spec("cow", 2);
    EXPECT_EQ(validationError(s), "generator 'cow': size 2 is outside [4, 4096]");
    s = spec("cow", 8192);
    EXPECT_EQ(validationError(s), "generator 'cow': size 8192 is outside [4, 4096]");

    s = spec("zebra");
    EXPECT_THAT(validationError(s), HasSubstr("generator 'zebra': unknown generator"));
    EXPECT_THAT(validationError(s), HasSubstr("leopard"));

    EXPECT_THROW(fur::generateTexture(spec("zebra")), fur::Error);
    for (const std::string& name : generatorNames())
        EXPECT_EQ(validationError(spec(name)), "no error") << name;
}

// --- every generator, several sizes -------------------------------------------

class EveryGenerator : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryGenerator, ShapeAndEightBitLevelsAtSeveralSizes)
{
    const fur::GeneratorInfo& info = *fur::findGenerator(GetParam());
    // Masks have one channel but the strands generator, which adds the
    // strand shape's two random channels (docs/strand-shape.md).
    const int channels = info.name == "strands"                   ? 3
                         : info.use == fur::TextureUse::Mask      ? 1
                         : info.use == fur::TextureUse::Direction ? 2
                                                                  : 4;
    for (int size : {fur::kMinGeneratedSize, 5, 17, 64, 256}) {
        const fur::Image image = fur::generateTexture(spec(info.name, size));
        ASSERT_EQ(image.width, size);
        ASSERT_EQ(image.height, size);
        ASSERT_EQ(image.channels, channels);
        ASSERT_EQ(image.pixels.size(), std::size_t(size) * size * channels);
        EXPECT_FALSE(image.highDynamicRange);
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            const float v = image.pixels[i];
            ASSERT_EQ(v, float(int(v * 255.0f + 0.5f)) / 255.0f)
                << info.name << " size " << size << " value " << i;
            if (channels == 4 && i % 4 == 3) {
                ASSERT_EQ(v, 1.0f) << "alpha";
            }
        }
    }
}

TEST_P(EveryGenerator, SameSeedSameBytesOtherSeedOtherImage)
{
    const fur::Image first = fur::generateTexture(spec(GetParam(), 128, 7));
    const fur::Image again = fur::generateTexture(spec(GetParam(), 128, 7));
    const fur::Image other = fur::generateTexture(spec(GetParam(), 128, 8));
    EXPECT_EQ(first.pixels, again.pixels);
    EXPECT_NE(first.pixels, other.pixels);
    // Not just a handful of texels: a new seed is a new pattern.
    std::size_t differing = 0;
    for (std::size_t i = 0; i < first.pixels.size(); ++i)
        differing += first.pixels[i] != other.pixels[i];
    EXPECT_GT(differing, first.pixels.size() / 4);
}

// Mean absolute difference between column x and column x+1 (wrapping), over all channels.
double columnStep(const fur::Image& image, int x)
{
    const int next = (x + 1) % image.width;
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int c = 0; c < image.channels; ++c)
            sum += std::abs(image.at(next, y, c) - image.at(x, y, c));
    return sum / (double(image.height) * image.channels);
}

double rowStep(const fur::Image& image, int y)
{
    const int next = (y + 1) % image.height;
    double sum = 0.0;
    for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < image.channels; ++c)
            sum += std::abs(image.at(x, next, c) - image.at(x, y, c));
    return sum / (double(image.width) * image.channels);
}

TEST_P(EveryGenerator, Tiles)
{
    // The wrap edge is one pair of lines against an interior averaged over 255,
    // and a pattern with long straight-ish edges (cow) makes single column
    // steps vary a lot; summing over seeds keeps the 1.5x margin about seams,
    // not about that sampling noise.
    double wrapColumns = 0.0, wrapRows = 0.0, interiorColumns = 0.0, interiorRows = 0.0;
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        const fur::Image image = fur::generateTexture(spec(GetParam(), 256, seed));
        for (int i = 0; i + 1 < image.width; ++i) {
            interiorColumns += columnStep(image, i) / (image.width - 1);
            interiorRows += rowStep(image, i) / (image.height - 1);
        }
        wrapColumns += columnStep(image, image.width - 1);
        wrapRows += rowStep(image, image.height - 1);
    }
    EXPECT_LE(wrapColumns, 1.5 * interiorColumns);
    EXPECT_LE(wrapRows, 1.5 * interiorRows);
    RecordProperty("wrapOverInteriorColumns", std::to_string(wrapColumns / interiorColumns));
    RecordProperty("wrapOverInteriorRows", std::to_string(wrapRows / interiorRows));
}

INSTANTIATE_TEST_SUITE_P(Generators, EveryGenerator, ::testing::ValuesIn(generatorNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

// A control for the tiling measure: cutting a tile out of a larger one makes a seam it must see.
TEST(TextureGeneratorTiling, MeasureDetectsASeam)
{
    const fur::Image big = fur::generateTexture(spec("chick", 512));
    fur::Image cut(256, 256, 4);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            for (int c = 0; c < 4; ++c)
                cut.at(x, y, c) = big.at(x + 100, y + 50, c);
    double interior = 0.0;
    for (int i = 0; i + 1 < cut.width; ++i)
        interior += columnStep(cut, i) / (cut.width - 1);
    // chick's soft noise does not change a lot between two columns 256 apart,
    // so this asks for a clear seam, not a dramatic one.
    EXPECT_GT(columnStep(cut, cut.width - 1), 1.2 * interior);
}

// --- masks ----------------------------------------------------------------------

struct Coverage {
    double zeros = 0; // share of texels that are 0
    double high = 0;  // share above 0.75
    double mean = 0;
    std::size_t levels = 0; // distinct values
};

Coverage coverage(const fur::Image& mask)
{
    Coverage c;
    std::set<float> distinct;
    // The profile (red): the strands generator's other channels are random values.
    const double n = double(mask.pixels.size() / std::size_t(mask.channels));
    for (std::size_t i = 0; i < mask.pixels.size(); i += std::size_t(mask.channels)) {
        const float v = mask.pixels[i];
        c.zeros += (v == 0.0f) / n;
        c.high += (v > 0.75f) / n;
        c.mean += v / n;
        distinct.insert(v);
    }
    c.levels = distinct.size();
    return c;
}

TEST(StrandMask, HasStrandsAndGaps)
{
    for (const std::string name : {"strands", "mossClumps"}) {
        const Coverage c = coverage(fur::generateTexture(spec(name)));
        EXPECT_GT(c.zeros, 0.05) << name;
        EXPECT_LT(c.zeros, 0.9) << name;
        EXPECT_GT(c.high, 0.02) << name;
        EXPECT_GT(c.levels, 50u) << name; // uneven: strands of many lengths
    }
}

TEST(StrandMask, EvenStrandsAreFullLength)
{
    fur::GeneratorSpec even = spec("strands");
    even.numbers["uneven"] = 0;
    even.numbers["softness"] = 0;
    const fur::Image image = fur::generateTexture(even);
    for (std::size_t i = 0; i < image.pixels.size(); i += std::size_t(image.channels))
        ASSERT_TRUE(image.pixels[i] == 0.0f || image.pixels[i] == 1.0f) << image.pixels[i];
    const Coverage c = coverage(image);
    EXPECT_GT(c.high, 0.2);

    // Uneven strands of the same layout are shorter on average.
    fur::GeneratorSpec uneven = even;
    uneven.numbers["uneven"] = 1;
    EXPECT_LT(coverage(fur::generateTexture(uneven)).mean, 0.7 * c.mean);
}

TEST(StrandMask, DensityControlsCoverage)
{
    double previous = -1.0;
    for (double density : {0.05, 0.2, 0.5, 1.0}) {
        fur::GeneratorSpec s = spec("strands");
        s.numbers["density"] = density;
        const double covered = 1.0 - coverage(fur::generateTexture(s)).zeros;
        EXPECT_GT(covered, previous) << "density " << density;
        previous = covered;
    }
    EXPECT_GT(previous, 0.5); // density 1: most of the skin has a strand
}

TEST(StrandMask, RadiusIsInTexels)
{
    fur::GeneratorSpec thin = spec("strands");
    thin.numbers["strandRadius"] = 1;
    fur::GeneratorSpec thick = thin;
    thick.numbers["strandRadius"] = 4;
    // Same coverage, fewer and larger strands: the texel-to-texel change drops.
    double thinStep = 0.0, thickStep = 0.0;
    const fur::Image a = fur::generateTexture(thin);
    const fur::Image b = fur::generateTexture(thick);
    for (int x = 0; x + 1 < 256; ++x) {
        thinStep += columnStep(a, x);
        thickStep += columnStep(b, x);
    }
    EXPECT_LT(thickStep, 0.6 * thinStep);
}

// --- diffuse colours ------------------------------------------------------------

TEST(DiffusePattern, LeopardIsWarmWithDarkRosettes)
{
    const fur::Image image = fur::generateTexture(spec("leopard"));
    const Mean m = meanColour(image);
    EXPECT_GT(m.r, m.g);
    EXPECT_GT(m.g, m.b);
    EXPECT_GT(m.r, m.b + 0.25);
    std::size_t dark = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            dark += image.at(x, y, 0) < 0.3f;
    const double darkShare = double(dark) / (image.width * image.height);
    EXPECT_GT(darkShare, 0.04); // rings and spots
    EXPECT_LT(darkShare, 0.4);  // on a golden coat
}

TEST(DiffusePattern, CowIsBlackAndWhite)
{
    const fur::Image image = fur::generateTexture(spec("cow"));
    std::size_t black = 0, white = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const float r = image.at(x, y, 0), g = image.at(x, y, 1), b = image.at(x, y, 2);
            black += std::max({r, g, b}) < 0.15f;
            white += std::min({r, g, b}) > 0.8f;
        }
    }
    const double n = double(image.width) * image.height;
    EXPECT_GT(black / n, 0.2);
    EXPECT_GT(white / n, 0.3);

    fur::GeneratorSpec mostlyBlack = spec("cow");
    mostlyBlack.numbers["coverage"] = 0.8;
    const Mean m = meanColour(fur::generateTexture(mostlyBlack));
    EXPECT_LT(m.g, meanColour(image).g - 0.2); // coverage is the black share
}

TEST(DiffusePattern, ChickIsYellow)
{
    const Mean m = meanColour(fur::generateTexture(spec("chick")));
    EXPECT_GT(m.r, 0.8);
    EXPECT_GT(m.g, 0.65);
    EXPECT_LT(m.b, 0.45);
}

TEST(DiffusePattern, WolfIsGreyish)
{
    const fur::Image image = fur::generateTexture(spec("wolf"));
    const Mean m = meanColour(image);
    EXPECT_LT(std::abs(m.r - m.b), 0.12);
    EXPECT_LT(std::abs(m.r - m.g), 0.08);
    EXPECT_GT(m.g, 0.3);
    EXPECT_LT(m.g, 0.75);
    EXPECT_GE(m.r, m.b); // a touch of brown, never blue
}

TEST(DiffusePattern, MossIsGreen)
{
    const Mean m = meanColour(fur::generateTexture(spec("moss")));
    EXPECT_GT(m.g, m.r + 0.1);
    EXPECT_GT(m.g, m.b + 0.1);
}

TEST(DiffusePattern, ColourParametersRecolour)
{
    fur::GeneratorSpec blueChick = spec("chick");
    blueChick.colours["yellow"] = {0.1, 0.2, 0.9};
    blueChick.colours["warm"] = {0.1, 0.2, 0.9};
    const Mean m = meanColour(fur::generateTexture(blueChick));
    EXPECT_GT(m.b, 0.8);
    EXPECT_LT(m.r, 0.2);
}

TEST(DiffusePattern, MossTopsLineUpWithMossClumps)
{
    // Same seed and clump count: bright diffuse texels sit on tall mask texels.
    const fur::Image diffuse = fur::generateTexture(spec("moss", 128, 5));
    const fur::Image mask = fur::generateTexture(spec("mossClumps", 128, 5));
    double sumD = 0, sumM = 0, sumDD = 0, sumMM = 0, sumDM = 0;
    const double n = 128.0 * 128.0;
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 128; ++x) {
            const double d = diffuse.at(x, y, 1), k = mask.at(x, y);
            sumD += d, sumM += k, sumDD += d * d, sumMM += k * k, sumDM += d * k;
        }
    }
    const double cov = sumDM / n - sumD / n * sumM / n;
    const double correlation =
        cov / std::sqrt((sumDD / n - sumD * sumD / (n * n)) * (sumMM / n - sumM * sumM / (n * n)));
    EXPECT_GT(correlation, 0.3);
}

} // namespace
