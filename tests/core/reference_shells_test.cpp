// The reference's own shell derivation against numbers worked by hand from
// the original demo's formulas (docs/design.md, "The original demo"), written here as literals.
#include "reference/reference_shells.hpp"

#include <fur/preset/builtin_presets.hpp>
#include <fur/render/shell_groups.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace {

fur::Preset leopard()
{
    return *fur::findBuiltinPreset("leopard");
}

} // namespace

TEST(ReferenceShells, OneVertexOfLeopardAtTheDemosFiguresPinned)
{
    // Leopard: 20 layers, thickness 0.15, waveScale 0.5, stiffness 2.75;
    // sway period 1.5 s, gust period 8.31 s, gust 0.4 .. 1.0. Shell i = 9 of
    // the vertex p = (10, -5, 25) with normal +Z, at t = 0.4 s:
    //   gust       = 0.4 + 0.6 (sin(2 pi 0.4 / 8.31) / 2 + 0.5) = 0.78935502522767
    //   phase      = 2 pi (0.4 / 1.5)                          = 1.67551608191456
    //   waveFinal  = 0.5 gust (9 / 20)^2.75                    = 0.04391135062698
    //   f          = (9 + 1) 0.15                              = 1.5
    //   x = 10 + sin(phase + (10 - 5 + 25) 0.1376) waveFinal   = 9.97973553721275
    //   y = -5 + cos(phase + (10 + 5 + 25) 0.3726) waveFinal   = -5.02826305383909
    //   z = 25 + 1.5 + sin(phase + (10 - 5 - 25) 0.2546) waveFinal = 26.51191939737629
    const fur::Preset p = leopard();
    const fur::reference::WindState wind = fur::reference::windAt(p.wind, 0.4);
    EXPECT_NEAR(wind.phase, 1.67551608191456, 1e-12);
    EXPECT_NEAR(wind.amplitude, 0.5 * 0.78935502522767, 1e-12);
    const fur::reference::ShellSet shells = fur::reference::shellSet(p, 20);
    EXPECT_DOUBLE_EQ(shells.offset(9, p.shells.thickness), 1.5);
    EXPECT_DOUBLE_EQ(shells.layerCoefficient(9), 0.45);
    const glm::dvec3 v = fur::reference::shellPoint({10.0, -5.0, 25.0}, {0.0, 0.0, 1.0}, 1.0, 1.5, 0.45, wind,
                                                    p.wind.stiffness);
    EXPECT_NEAR(v.x, 9.97973553721275, 1e-12);
    EXPECT_NEAR(v.y, -5.02826305383909, 1e-12);
    EXPECT_NEAR(v.z, 26.51191939737629, 1e-12);
}

TEST(ReferenceShells, GustRunsFromFourTenthsToOneOverItsPeriod)
{
    const fur::Preset p = leopard();
    // sin(2 pi g) = 1 at g = 1/4, -1 at g = 3/4 of 8.31 s.
    EXPECT_NEAR(fur::reference::windAt(p.wind, 8.31 / 4).amplitude, 0.5, 1e-12);
    EXPECT_NEAR(fur::reference::windAt(p.wind, 8.31 * 3 / 4).amplitude, 0.5 * 0.4, 1e-12);
    // A day later the same phase, to the last bits fmod keeps.
    EXPECT_NEAR(fur::reference::windAt(p.wind, 0.4 + 1.5 * 8.31 * 100000).phase, 1.67551608191456, 1e-6);
    fur::Preset still = p;
    still.wind.waveScale = 0.0;
    EXPECT_FALSE(fur::reference::windAt(still.wind, 3.0).moving);
}

TEST(ReferenceShells, DirectionalBendIsTheUnitDirectionTimesStrengthAndGust)
{
    fur::WindSettings w = leopard().wind;
    w.direction = {3.0, 0.0, 4.0};
    w.strength = 2.0;
    const fur::reference::WindState at = fur::reference::windAt(w, 8.31 / 4); // gust 1
    EXPECT_NEAR(at.bend.x, 1.2, 1e-12);
    EXPECT_NEAR(at.bend.y, 0.0, 1e-12);
    EXPECT_NEAR(at.bend.z, 1.6, 1e-12);
    // At the root (coefficient 0) nothing moves; at the tip the full bend.
    const glm::dvec3 root = fur::reference::shellPoint({0, 0, 0}, {0, 0, 1}, 1.0, 0.0, 0.0, at, 2.75);
    EXPECT_DOUBLE_EQ(root.x, 0.0);
    EXPECT_DOUBLE_EQ(root.z, 0.0);
}

TEST(ReferenceShells, CountsAlphaRulesAndGroupsWorkedByHand)
{
    const fur::Preset p = leopard(); // 20 layers, opacity correction on
    EXPECT_EQ(fur::reference::shellSet(p, 20).alpha, fur::reference::ShellAlpha::Plain);
    const fur::reference::ShellSet more = fur::reference::shellSet(p, 40);
    EXPECT_EQ(more.alpha, fur::reference::ShellAlpha::Power);
    EXPECT_DOUBLE_EQ(more.exponent, 0.5);
    EXPECT_DOUBLE_EQ(more.offset(39, 0.15), 3.0) << "the fur keeps its length: 20 x 0.15";
    EXPECT_DOUBLE_EQ(more.offset(0, 0.15), 0.075);

    // 20 authored shells by 6 drawn: j -> floor(6 j / 20) gives
    // 0-3, 4-6, 7-9, 10-13, 14-16, 17-19.
    const fur::reference::ShellSet six = fur::reference::shellSet(p, 6);
    EXPECT_EQ(six.alpha, fur::reference::ShellAlpha::Groups);
    const std::vector<std::pair<int, int>> expected{{0, 3}, {4, 6}, {7, 9}, {10, 13}, {14, 16}, {17, 19}};
    EXPECT_EQ(six.groups, expected);
    EXPECT_DOUBLE_EQ(six.offset(5, 0.15), 3.0) << "the last drawn shell at the fur's full length";
    const fur::reference::ShellSet one = fur::reference::shellSet(p, 1);
    EXPECT_EQ(one.groups, (std::vector<std::pair<int, int>>{{0, 19}}));

    fur::Preset plain = p;
    plain.shells.opacityCorrection = false;
    EXPECT_EQ(fur::reference::shellSet(plain, 6).alpha, fur::reference::ShellAlpha::Plain);
    EXPECT_EQ(fur::reference::shellSet(p, 0).drawn, 1) << "clamped to [1, 256]";
    EXPECT_EQ(fur::reference::shellSet(p, 1000).drawn, 256);
}

TEST(ReferenceShells, GroupsAgreeWithTheRenderersOwnDerivation)
{
    // Two derivations of one partition: the renderer's first shell of group
    // k is ceil(k N / M); the reference puts shell j in group floor(j M / N).
    // A shifted boundary changes an image by less than the GPU-vs-reference
    // threshold can see, so they are compared here, for every count.
    fur::Preset p = leopard();
    for (int n = 1; n <= 64; ++n) {
        p.shells.layers = n;
        for (int m = 1; m < n; ++m) {
            const fur::reference::ShellSet set = fur::reference::shellSet(p, m);
            ASSERT_EQ(set.groups.size(), std::size_t(m));
            for (int k = 0; k < m; ++k) {
                EXPECT_EQ(set.groups[std::size_t(k)].first, fur::shellGroupBegin(k, n, m))
                    << m << " of " << n;
                EXPECT_EQ(set.groups[std::size_t(k)].second + 1, fur::shellGroupBegin(k + 1, n, m));
            }
        }
    }
}
