#include <fur/preset/builtin_presets.hpp>
#include <fur/render/camera.hpp>
#include <fur/render/shell_groups.hpp>
#include <fur/render/shell_model.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

TEST(ShellModel, AuthoredCountIsTheDemo)
{
    const fur::Preset leopard = fur::defaultPreset();
    const fur::ShellFrame f = fur::shellFrame(leopard, 0.0, 0);
    EXPECT_EQ(f.authored, 20);
    EXPECT_EQ(f.drawn, 20);
    EXPECT_DOUBLE_EQ(f.spacing, 0.15);
    EXPECT_FALSE(f.opacityCorrected);
    EXPECT_EQ(f.opacityExponent, 1.0);
    EXPECT_TRUE(f.wind);
}

TEST(ShellModel, FewerShellsKeepTheFurLengthAndCorrectOpacity)
{
    const fur::Preset leopard = fur::defaultPreset();
    const fur::ShellFrame f = fur::shellFrame(leopard, 0.0, 5);
    EXPECT_EQ(f.drawn, 5);
    EXPECT_DOUBLE_EQ(f.spacing * f.drawn, 0.15 * 20);
    EXPECT_TRUE(f.opacityCorrected);
    EXPECT_DOUBLE_EQ(f.opacityExponent, 4.0);
    fur::Preset off = leopard;
    off.shells.opacityCorrection = false;
    EXPECT_FALSE(fur::shellFrame(off, 0.0, 5).opacityCorrected);
}

TEST(ShellModel, FewerShellsThanAuthoredAreGrouped)
{
    const fur::Preset leopard = fur::defaultPreset(); // N = 20
    EXPECT_TRUE(fur::shellFrame(leopard, 0.0, 1).grouped);
    EXPECT_TRUE(fur::shellFrame(leopard, 0.0, 5).grouped);
    EXPECT_TRUE(fur::shellFrame(leopard, 0.0, 19).grouped);
    EXPECT_FALSE(fur::shellFrame(leopard, 0.0, 20).grouped);
    EXPECT_FALSE(fur::shellFrame(leopard, 0.0, 40).grouped) << "more shells than authored: the power";
    EXPECT_TRUE(fur::shellFrame(leopard, 0.0, 40).opacityCorrected);
    EXPECT_TRUE(fur::shellFrame(leopard, 0.0, 40).powerCorrected());
    EXPECT_FALSE(fur::shellFrame(leopard, 0.0, 5).powerCorrected()) << "grouped instead";
    fur::Preset off = leopard;
    off.shells.opacityCorrection = false;
    EXPECT_FALSE(fur::shellFrame(off, 0.0, 5).grouped);
}

TEST(ShellGroups, GroupsPartitionTheAuthoredShellsEvenly)
{
    for (int n = 1; n <= 64; ++n) {
        for (int m = 1; m <= n; ++m) {
            SCOPED_TRACE(std::to_string(m) + " of " + std::to_string(n));
            EXPECT_EQ(fur::shellGroupBegin(0, n, m), 0);
            EXPECT_EQ(fur::shellGroupBegin(m, n, m), n);
            int smallest = n, largest = 0;
            for (int k = 0; k < m; ++k) {
                const int size = fur::shellGroupBegin(k + 1, n, m) - fur::shellGroupBegin(k, n, m);
                smallest = std::min(smallest, size);
                largest = std::max(largest, size);
            }
            EXPECT_GE(smallest, 1);
            EXPECT_LE(largest - smallest, 1);
        }
    }
    EXPECT_EQ(fur::shellGroupBegin(1, 20, 3), 7); // ceil(20 / 3)
    EXPECT_EQ(fur::shellGroupBegin(2, 20, 3), 14);
}

TEST(ShellGroups, AuthoredColoursAreTheRampAtEachAuthoredHeight)
{
    const fur::ColourRamp ramp = fur::ColourRamp::twoStop({0.0, 0.2, 0.4, 1.0}, {1.0, 0.6, 0.4, 0.0});
    const std::vector<float> rgba = fur::authoredShellColours(ramp, 8);
    ASSERT_EQ(rgba.size(), 32u);
    for (int j = 0; j < 8; ++j)
        for (int c = 0; c < 4; ++c)
            EXPECT_FLOAT_EQ(rgba[std::size_t(j * 4 + c)], float(ramp.sample(j / 8.0)[c]));
}

TEST(ShellModel, DemoWindAtAGivenTimePinned)
{
    // Worked by hand from the original demo's formulas (docs/design.md, "The original demo") for
    // t = 0.4 s: phase = 2 pi 0.4 / 1.5, gust = 0.4 + 0.6 (sin(2 pi 0.4 / 8.31) / 2 + 0.5).
    const fur::ShellFrame f = fur::shellFrame(*fur::findBuiltinPreset("leopard"), 0.4, 0);
    EXPECT_NEAR(f.phase, 1.67551608191456, 1e-12);
    EXPECT_NEAR(f.waveScaleNow, 0.5 * 0.78935502522767, 1e-12);
    EXPECT_DOUBLE_EQ(f.spacing, 0.15);
    EXPECT_DOUBLE_EQ(f.layerDivisor, 20.0);
}

TEST(ShellModel, GustRunsBetweenTheDemosLimits)
{
    const fur::WindSettings w;
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 1000; ++i) {
        const double g = fur::gustFactor(w, 8.31 * i / 1000.0);
        lo = std::min(lo, g);
        hi = std::max(hi, g);
    }
    EXPECT_NEAR(lo, 0.4, 1e-4);
    EXPECT_NEAR(hi, 1.0, 1e-4);
    // The demo's formula at a quarter period: 0.4 + 0.6 * (sin(pi/2)/2 + 0.5) = 1.
    EXPECT_NEAR(fur::gustFactor(w, 8.31 / 4), 1.0, 1e-12);
}

TEST(ShellModel, PhaseWrapsInDoubleForLongSessions)
{
    // t and t + k periods give the same phase, even for huge k.
    const double period = 1.5;
    for (double k : {1.0, 1e3, 1e6, 1e8}) {
        const double a = fur::wrappedPhase(0.3, period);
        const double b = fur::wrappedPhase(0.3 + k * period, period);
        EXPECT_NEAR(a, b, 1e-6) << k;
    }
    for (double t : {-5.0, 0.0, 1.4999999999, 1e12})
        EXPECT_TRUE(fur::wrappedPhase(t, period) >= 0.0 && fur::wrappedPhase(t, period) < 1.0) << t;
    EXPECT_EQ(fur::wrappedPhase(1.0, 0.0), 0.0);
}

TEST(ShellModel, StillWindIsNoWind)
{
    fur::Preset moss = *fur::findBuiltinPreset("moss");
    EXPECT_FALSE(fur::shellFrame(moss, 3.0, 0).wind);
    moss.wind.strength = 1.0;
    const fur::ShellFrame f = fur::shellFrame(moss, 0.0, 0);
    EXPECT_TRUE(f.wind);
    EXPECT_NEAR(glm::length(f.bend), fur::gustFactor(moss.wind, 0.0), 1e-12);
}

TEST(Camera, DemoCameraFigures)
{
    const fur::Camera c = fur::demoCamera();
    EXPECT_EQ(c.eye, glm::dvec3(190, 0, 270));
    EXPECT_EQ(c.fovYDegrees, 15.0);
    EXPECT_EQ(c.nearPlane, 20.0);
    EXPECT_EQ(c.farPlane, 1000.0);
}

TEST(Camera, FramingKeepsTheBoundsInViewAtAnyScale)
{
    for (double scale : {0.01, 1.0, 10000.0}) {
        SCOPED_TRACE(scale);
        fur::Bounds b{glm::dvec3(-scale) + 3.0 * scale, glm::dvec3(scale) + 3.0 * scale};
        fur::OrbitCamera orbit;
        orbit.frame(b, 16.0 / 9.0);
        const fur::Camera cam = orbit.toCamera(b);
        const glm::dmat4 vp = cam.projection(16.0 / 9.0) * cam.view();
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 p = b.corner(corner);
            const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
            const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
            EXPECT_LT(std::abs(ndc.x), 1.0);
            EXPECT_LT(std::abs(ndc.y), 1.0);
            EXPECT_GT(ndc.z, -1.0);
            EXPECT_LT(ndc.z, 1.0);
        }
        EXPECT_LT(cam.farPlane / cam.nearPlane, 1e4 + 1);
    }
}

TEST(Camera, AnOrbitCameraLookingFromAnEyeGivesThatEyeBack)
{
    // Z up and glTF's Y up: toCamera puts the eye back where it was.
    for (const glm::dvec3 up : {glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0)}) {
        const glm::dvec3 eye{70.0, -110.0, 60.0}, target{1.0, 2.0, 22.0};
        const fur::OrbitCamera o = fur::OrbitCamera::lookingAt(eye, target, up, 32.0);
        const fur::Camera c = o.toCamera(fur::Bounds{target - 5.0, target + 5.0});
        EXPECT_NEAR(glm::length(c.eye - eye), 0.0, 1e-9);
        EXPECT_EQ(c.target, target);
        EXPECT_EQ(c.fovYDegrees, 32.0);
    }
    // A quarter turn about a centre: the centre stays, a point a unit east
    // of it goes a unit north (+Z up).
    const glm::dmat4 turn = fur::turntableAbout(glm::half_pi<double>(), {0, 0, 1}, {5.0, 5.0, 0.0});
    const glm::dvec4 centre = turn * glm::dvec4(5.0, 5.0, 0.0, 1.0);
    const glm::dvec4 east = turn * glm::dvec4(6.0, 5.0, 0.0, 1.0);
    EXPECT_NEAR(glm::length(glm::dvec3(centre) - glm::dvec3(5.0, 5.0, 0.0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::dvec3(east) - glm::dvec3(5.0, 6.0, 0.0)), 0.0, 1e-12);
}

TEST(Camera, OrbitPitchStaysBelowThePoles)
{
    fur::OrbitCamera o;
    o.orbit(0.0, 10.0);
    EXPECT_LT(o.pitch, glm::half_pi<double>());
    o.orbit(0.0, -20.0);
    EXPECT_GT(o.pitch, -glm::half_pi<double>());
    o.zoom(-1.0);
    EXPECT_GT(o.distance, 0.0);
}
