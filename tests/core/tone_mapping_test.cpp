// The lit frame's tone curve (fur/lighting/tone_mapping.hpp) worked by hand,
// and its inverse, which clears a graded frame to the user's background.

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
