// The reference's hair shading against expectations derived by hand from
// docs/shading.md's formulas: where a lobe peaks, what Kajiya-Kay diffuse
// depends on, when the rim vanishes, the occlusion curve, the strand tangent.

#include "reference/reference_lighting.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace {

using fur::reference::LitFrame;
using fur::reference::LitVaryings;

constexpr double kPi = std::numbers::pi;

// A frame with one white light of radiance 1 towards `l` and nothing else
// switched on; the caller turns on the term under test.
LitFrame oneLight(const glm::dvec3& l)
{
    LitFrame f;
    f.lights = {{glm::normalize(l), glm::dvec3(1.0)}};
    f.shading.model = fur::ShadingModel::Hair;
    f.shading.primary.strength = 0.0;
    f.shading.secondary.strength = 0.0;
    f.shading.rimStrength = 0.0;
    f.shading.occlusion = 0.0;
    return f;
}

// One vertex at the mesh origin with normal n and strand tangent t, seen
// from direction v (the eye at any distance: only the direction counts).
// The model matrix is the identity. At a vertex the per-vertex terms are
// exact, so what the fragment gets is the formula's value there.
LitVaryings at(LitFrame& f, const glm::dvec3& n, const glm::dvec3& t, const glm::dvec3& v)
{
    f.eyeFromOrigin = v * 10.0;
    return f.strandVaryings(glm::dvec3(0.0), n, t);
}

// The light that makes the half vector `h` for the view `v`: L = 2 (h.v) h - v.
glm::dvec3 lightFor(const glm::dvec3& h, const glm::dvec3& v)
{
    return 2.0 * glm::dot(h, v) * h - v;
}

} // namespace

TEST(HairShading, ALobePeaksWhereTheShiftedTangentIsPerpendicularToH)
{
    const glm::dvec3 n(0, 0, 1), t(1, 0, 0);
    const double shift = 0.3;
    const glm::dvec3 shifted = glm::normalize(t + shift * n); // T'
    // H in the T-N plane, at angle a from N towards T: T'.H = 0 where
    // tan(a) = -shift (the highlight moves against the shift along T).
    const double peak = std::atan(-shift);
    const glm::dvec3 v = glm::normalize(glm::dvec3(0.0, 0.6, 1.0));
    const auto lobeAt = [&](double a) {
        const glm::dvec3 h(std::sin(a), 0.0, std::cos(a));
        // Keep H exactly: make V symmetric to L about it.
        const glm::dvec3 view = glm::normalize(v - glm::dot(v, h) * h) * std::sin(0.4) + h * std::cos(0.4);
        LitFrame f = oneLight(lightFor(h, view));
        f.shading.primary = {{1.0, 1.0, 1.0}, 1.0, 64.0, shift};
        return fur::reference::lightStrand(f, at(f, n, t, view), 1.0).specular.r;
    };
    EXPECT_NEAR(glm::dot(shifted, glm::dvec3(std::sin(peak), 0.0, std::cos(peak))), 0.0, 1e-12);
    // At the peak smoothstep(-1, 0, 0) = 1 and sin = 1: the lobe's strength.
    EXPECT_NEAR(lobeAt(peak), 1.0, 1e-9);
    for (const double d : {-0.2, -0.05, -0.01, 0.01, 0.05, 0.2}) {
        // Off the peak by d: T'.H = sin(-d) ... the lobe is cos(d)^64 on the
        // side where T'.H > 0 and smaller still on the other.
        EXPECT_LT(lobeAt(peak + d), lobeAt(peak)) << d;
        EXPECT_LE(lobeAt(peak + d), std::pow(std::cos(d), 64.0) + 1e-9) << d;
    }
    EXPECT_NEAR(lobeAt(peak + 0.1), std::pow(std::cos(0.1), 64.0), 1e-9); // T'.H < 0 side: smoothstep ~ 1
}

TEST(HairShading, KajiyaKayDiffuseDependsOnlyOnTheAngleToTheTangent)
{
    const glm::dvec3 n(0, 0, 1);
    const glm::dvec3 t = glm::normalize(glm::dvec3(1.0, 0.0, 0.4));
    const glm::dvec3 u = glm::normalize(glm::cross(t, n)), w = glm::cross(t, u);
    const double angle = 50.0 * kPi / 180.0;
    for (int k = 0; k < 12; ++k) {
        const double phi = 2.0 * kPi * k / 12.0;
        const glm::dvec3 l = std::cos(angle) * t + std::sin(angle) * (std::cos(phi) * u + std::sin(phi) * w);
        LitFrame f = oneLight(l);
        f.shading.normalBlend = 0.0; // pure Kajiya-Kay
        const double d = fur::reference::lightStrand(f, at(f, n, t, n), 1.0).diffuse.r;
        EXPECT_NEAR(d, std::sin(angle), 1e-12) << k;
    }
    // normalBlend 1: the wrapped Lambert of N, (N.L + w) / (1 + w), clamped.
    LitFrame f = oneLight({0.0, 0.0, -1.0}); // from below
    f.shading.normalBlend = 1.0;
    f.shading.wrap = 0.5;
    EXPECT_NEAR(fur::reference::lightStrand(f, at(f, n, glm::dvec3(1, 0, 0), n), 1.0).diffuse.r, 0.0, 1e-12);
    f.lights[0].direction = glm::normalize(glm::dvec3(1.0, 0.0, 0.0)); // grazing: N.L = 0
    EXPECT_NEAR(fur::reference::lightStrand(f, at(f, n, glm::dvec3(0, 1, 0), n), 1.0).diffuse.r, 0.5 / 1.5,
                1e-12);
}

TEST(HairShading, TheRimVanishesForALightBehindTheCameraAndPeaksBehindTheModel)
{
    const glm::dvec3 n(0, 0, 1), t(1, 0, 0);
    const glm::dvec3 v = glm::normalize(glm::dvec3(0.0, 1.0, 0.2));
    LitFrame f = oneLight(v); // the light where the eye is
    f.shading.rimStrength = 2.0;
    f.shading.rimColour = {1.0, 0.5, 0.25};
    f.shading.rimPower = 3.0;
    f.shading.rimFocus = 2.0;
    EXPECT_EQ(fur::reference::lightStrand(f, at(f, n, t, v), 1.0).specular, glm::dvec3(0.0));
    // From straight behind (L = -V) at a grazing view (N.V = 0): strength x colour.
    const glm::dvec3 grazing(0.0, 1.0, 0.0);
    f.lights[0].direction = -grazing;
    const glm::dvec3 rim = fur::reference::lightStrand(f, at(f, n, t, grazing), 1.0).specular;
    EXPECT_NEAR(rim.r, 2.0, 1e-12);
    EXPECT_NEAR(rim.g, 1.0, 1e-12);
    EXPECT_NEAR(rim.b, 0.5, 1e-12);
    // Facing the viewer (N.V = 1) no rim: pow(1 - 1, 3) = 0.
    f.lights[0].direction = -n;
    EXPECT_EQ(fur::reference::lightStrand(f, at(f, n, t, n), 1.0).specular, glm::dvec3(0.0));
}

TEST(HairShading, OcclusionDarkensTowardsTheRootByItsCurve)
{
    fur::ShadingSettings s;
    s.occlusion = 0.6;
    s.occlusionCurve = 2.0;
    EXPECT_DOUBLE_EQ(fur::reference::occlusionAt(s, 0.0), 0.4);
    EXPECT_DOUBLE_EQ(fur::reference::occlusionAt(s, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(fur::reference::occlusionAt(s, 0.5), 1.0 - 0.6 * 0.25);
}

TEST(HairShading, TheSecondaryLobeIsTintedByTheAlbedoAndMasked)
{
    const glm::dvec3 n(0, 0, 1), t(1, 0, 0);
    LitFrame f = oneLight(n);
    f.shading.normalBlend = 1.0;
    f.shading.wrap = 0.0;
    f.shading.secondary = {{1.0, 1.0, 1.0}, 1.0, 8.0, 0.0};
    // Light and eye along N: H = N, T'.H = 0, the lobe is 1.
    const fur::reference::StrandLight half = fur::reference::lightStrand(f, at(f, n, t, n), 0.5);
    EXPECT_NEAR(half.tinted.r, 0.5, 1e-12);
    const glm::dvec3 albedo(0.2, 0.4, 0.8);
    // An occlusion factor of 0.5: 0.5 (albedo (diffuse 1 + ambient 0 + tinted 0.5) + specular 0).
    const glm::dvec3 c = fur::reference::litStrand(albedo, half, 0.5);
    EXPECT_NEAR(c.r, 0.5 * 0.2 * 1.5, 1e-12);
    EXPECT_NEAR(c.b, 0.5 * 0.8 * 1.5, 1e-12);
}

TEST(HairShading, TheStrandTangentIsTheNormalPlusTheBendsDerivative)
{
    const glm::dvec3 p(3.0, -2.0, 5.0), n(0.0, 0.0, 1.0);
    fur::reference::WindState still;
    EXPECT_EQ(glm::normalize(fur::reference::strandTangent(p, n, 1.0, 3.0, 0.15, 0.4, still, 2.75)), n);
    // Stiffness 1: the bend weight is h x hairLength, so d/dh adds
    // hairLength x (sway amplitude x (sin, cos, sin)(phase + ...) + bend).
    fur::reference::WindState wind;
    wind.moving = true;
    wind.phase = 1.1;
    wind.amplitude = 0.4;
    wind.bend = {0.5, 0.0, 0.0};
    const double hairLength = 0.8, furLength = 2.4;
    const glm::dvec3 sway(std::sin(1.1 + (3.0 - 2.0 + 5.0) * 0.1376),
                          std::cos(1.1 + (3.0 + 2.0 + 5.0) * 0.3726),
                          std::sin(1.1 + (3.0 - 2.0 - 5.0) * 0.2546));
    const glm::dvec3 expected = n * furLength + (sway * 0.4 + wind.bend) * hairLength;
    const glm::dvec3 got = fur::reference::strandTangent(p, n, hairLength, furLength, 0.12, 0.5, wind, 1.0);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], expected[c], 1e-6) << c;
}

TEST(HairShading, TheNoiseMaskIsContinuousBoundedAndSeeded)
{
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < 400; ++i) {
        const glm::dvec2 uv(0.013 * i, 0.029 * i - 3.0);
        const double m = fur::reference::noiseMask(uv, 4.0, 7);
        EXPECT_GE(m, 0.0);
        EXPECT_LT(m, 1.0);
        sum += m;
        ++count;
        // Continuous: across a cell boundary the value moves by little.
        EXPECT_NEAR(fur::reference::noiseMask(uv + glm::dvec2(1e-7), 4.0, 7), m, 1e-5);
    }
    EXPECT_NEAR(sum / count, 0.5, 0.1);
    EXPECT_NE(fur::reference::noiseMask({0.3, 0.7}, 4.0, 7), fur::reference::noiseMask({0.3, 0.7}, 4.0, 8));
}
