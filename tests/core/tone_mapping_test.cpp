// The lit frame's tone curve (fur/lighting/tone_mapping.hpp) worked by hand,
// and its inverse, which clears a graded frame to the user's background;
// the sRGB curve of linear light.

#include <fur/image/colour_space.hpp>
#include <fur/lighting/stage.hpp>
#include <fur/lighting/tone_mapping.hpp>

#include <gtest/gtest.h>

TEST(ToneMapping, TheFilmicCurveWorkedByHand)
{
    using fur::ToneMapping;
    // f(x) = x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14)
    EXPECT_EQ(fur::toneMapped(0.0, ToneMapping::Filmic), 0.0);
    EXPECT_NEAR(fur::toneMapped(1.0, ToneMapping::Filmic), 2.54 / 3.16, 1e-12);
    EXPECT_NEAR(fur::toneMapped(0.5, ToneMapping::Filmic), 0.5 * 1.285 / (0.5 * 1.805 + 0.14), 1e-12);
    // It rises through every value up to white, which it reaches at x = 7.24
    // (0.08 x² - 0.56 x - 0.14 = 0), and stays there (2.51 / 2.43 > 1, clamped).
    double last = 0.0;
    for (double x = 0.01; x < 7.2; x *= 1.3) {
        const double y = fur::toneMapped(x, ToneMapping::Filmic);
        EXPECT_GT(y, last) << x;
        last = y;
    }
    EXPECT_EQ(fur::toneMapped(100.0, ToneMapping::Filmic), 1.0);
    // None: clamped, as an 8-bit target keeps it.
    EXPECT_EQ(fur::toneMapped(0.25, ToneMapping::None), 0.25);
    EXPECT_EQ(fur::toneMapped(1.5, ToneMapping::None), 1.0);
    EXPECT_EQ(fur::toneMapped(-0.5, ToneMapping::Filmic), 0.0);
}

TEST(ToneMapping, TheInverseGivesBackEveryValueInZeroToOne)
{
    for (const fur::ToneMapping curve : {fur::ToneMapping::None, fur::ToneMapping::Filmic})
        for (int k = 0; k <= 255; ++k) {
            const double y = k / 255.0;
            const double x = fur::toneMappedInverse(y, curve);
            EXPECT_GE(x, 0.0);
            EXPECT_NEAR(fur::toneMapped(x, curve), y, 1e-12) << k;
        }
}

// The sRGB curve (fur/image/colour_space.hpp) that linear light decodes and
// encodes by, at values worked by hand from IEC 61966-2-1.
TEST(ColourSpace, TheSrgbCurveWorkedByHand)
{
    EXPECT_EQ(fur::srgbToLinear(0.0), 0.0);
    EXPECT_NEAR(fur::srgbToLinear(1.0), 1.0, 1e-15);
    // ((0.5 + 0.055) / 1.055)^2.4 = 0.526066^2.4 = exp(2.4 x -0.642326)
    EXPECT_NEAR(fur::srgbToLinear(0.5), 0.214041, 1e-6);
    // The linear segment: 0.02 / 12.92; the two pieces meet at the knee.
    EXPECT_NEAR(fur::srgbToLinear(0.02), 0.02 / 12.92, 1e-15);
    EXPECT_NEAR(fur::srgbToLinear(0.04045), 0.0031308, 1e-7);
    EXPECT_NEAR(fur::linearToSrgb(0.0031308), 0.04045, 1e-6);
    // Above 1 the curve goes on (a brightening ramp stop): (1.255 / 1.055)^2.4.
    EXPECT_NEAR(fur::srgbToLinear(1.2), 1.516837, 1e-6);
    EXPECT_EQ(fur::srgbToLinear(-0.5), 0.0);
    // Encoding clamps to [0, 1] and undoes the decode.
    EXPECT_NEAR(fur::linearToSrgb(2.0), 1.0, 1e-12);
    EXPECT_EQ(fur::linearToSrgb(-1.0), 0.0);
    for (int k = 0; k <= 255; ++k)
        EXPECT_NEAR(fur::linearToSrgb(fur::srgbToLinear(k / 255.0)), k / 255.0, 1e-12) << k;
    // Alpha is coverage, not colour.
    EXPECT_EQ(fur::srgbToLinear(glm::dvec4(0.5, 0.5, 0.5, 0.5)).a, 0.5);
}

// A lit frame's hemisphere in linear light: its colours decoded (the SH of
// a hemisphere gives the sky exactly straight up).
TEST(ColourSpace, TheHemisphereIsDecodedForLinearLight)
{
    fur::Ambient a;
    a.kind = fur::AmbientKind::Hemisphere;
    a.sky = glm::dvec3(0.5, 1.0, 0.0);
    a.ground = glm::dvec3(0.2);
    const glm::dvec3 up = a.irradiance(glm::dmat3(1.0), true).evaluate({0.0, 0.0, 1.0});
    EXPECT_NEAR(up.r, 0.214041, 1e-6);
    EXPECT_NEAR(up.g, 1.0, 1e-9);
    EXPECT_NEAR(up.b, 0.0, 1e-9);
    const glm::dvec3 stored = a.irradiance(glm::dmat3(1.0), false).evaluate({0.0, 0.0, 1.0});
    EXPECT_NEAR(stored.r, 0.5, 1e-9);
}
