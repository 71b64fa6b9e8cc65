#include <fur/preset/colour_ramp.hpp>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

using fur::ColourRamp;
using fur::ColourStop;
using fur::RampInterpolation;

namespace {

void expectColour(const glm::dvec4& a, const glm::dvec4& b, double tol = 1e-12)
{
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(a[c], b[c], tol) << "channel " << c;
}

} // namespace

TEST(ColourRamp, TwoStopsEqualTheDemoMix)
{
    // The demo: vAO = mix(colorStart, colorEnd, layerCoeff), layerCoeff = i / N.
    const glm::dvec4 start(0.6, 0.6, 0.6, 1.0), end(1.0, 1.0, 1.0, 0.0);
    const ColourRamp ramp = ColourRamp::twoStop(start, end);
    for (int n : {7, 10, 13, 20}) {
        for (int i = 0; i < n; ++i) {
            const double t = double(i) / n;
            expectColour(ramp.sample(t), glm::mix(start, end, t));
        }
    }
}

TEST(ColourRamp, ValuesAboveOneAreKept)
{
    const ColourRamp ramp = ColourRamp::twoStop({1.15, 1.15, 1.15, 1.0}, {0.95, 0.95, 0.95, 0.2});
    expectColour(ramp.sample(0.0), {1.15, 1.15, 1.15, 1.0});
    expectColour(ramp.sample(0.5), {1.05, 1.05, 1.05, 0.6});
}

TEST(ColourRamp, OutsideTheStopsTheEndColoursHold)
{
    const ColourRamp ramp{{{0.25, glm::dvec4(0.1)}, {0.75, glm::dvec4(0.9)}}, RampInterpolation::Linear};
    expectColour(ramp.sample(0.0), glm::dvec4(0.1));
    expectColour(ramp.sample(1.0), glm::dvec4(0.9));
    expectColour(ramp.sample(0.5), glm::dvec4(0.5));
    expectColour(ramp.sample(std::nan("")), glm::dvec4(0.1));
}

TEST(ColourRamp, UnsortedStopsSampleAsSorted)
{
    const ColourRamp unsorted{{{1.0, glm::dvec4(1.0)}, {0.0, glm::dvec4(0.0)}, {0.5, glm::dvec4(0.2)}},
                              RampInterpolation::Linear};
    ColourRamp sorted = unsorted;
    sorted.stops = unsorted.sortedStops();
    EXPECT_EQ(sorted.stops[0].position, 0.0);
    EXPECT_EQ(sorted.stops[2].position, 1.0);
    for (double t = 0.0; t <= 1.0; t += 0.05)
        expectColour(unsorted.sample(t), sorted.sample(t));
    expectColour(unsorted.sample(0.25), glm::dvec4(0.1));
}

TEST(ColourRamp, CoincidentStopsJumpDeterministically)
{
    // Two stops at 0.5: below takes the first, at or above takes the last.
    const ColourRamp ramp{
        {{0.0, glm::dvec4(0.0)}, {0.5, glm::dvec4(0.4)}, {0.5, glm::dvec4(0.8)}, {1.0, glm::dvec4(1.0)}},
        RampInterpolation::Linear};
    expectColour(ramp.sample(0.25), glm::dvec4(0.2));
    expectColour(ramp.sample(0.5), glm::dvec4(0.8));
    expectColour(ramp.sample(0.75), glm::dvec4(0.9));
    for (double t = 0.0; t <= 1.0; t += 0.01)
        for (int c = 0; c < 4; ++c)
            EXPECT_TRUE(std::isfinite(ramp.sample(t)[c]));
    // All stops at one position: a step, never a division by zero.
    const ColourRamp allAtOne{{{0.3, glm::dvec4(0.0)}, {0.3, glm::dvec4(1.0)}}, RampInterpolation::Smooth};
    expectColour(allAtOne.sample(0.1), glm::dvec4(0.0));
    expectColour(allAtOne.sample(0.3), glm::dvec4(1.0));
}

TEST(ColourRamp, OneStopAndNoStops)
{
    const ColourRamp one{{{0.7, {0.1, 0.2, 0.3, 0.4}}}, RampInterpolation::Linear};
    for (double t : {0.0, 0.7, 1.0})
        expectColour(one.sample(t), {0.1, 0.2, 0.3, 0.4});
    const ColourRamp none{};
    expectColour(none.sample(0.5), glm::dvec4(1.0));
}

TEST(ColourRamp, ConstantAndSmoothInterpolation)
{
    ColourRamp ramp = ColourRamp::twoStop(glm::dvec4(0.0), glm::dvec4(1.0));
    ramp.interpolation = RampInterpolation::Constant;
    expectColour(ramp.sample(0.99), glm::dvec4(0.0));
    expectColour(ramp.sample(1.0), glm::dvec4(1.0));
    ramp.interpolation = RampInterpolation::Smooth;
    expectColour(ramp.sample(0.25), glm::dvec4(0.25 * 0.25 * (3 - 0.5)));
    expectColour(ramp.sample(0.5), glm::dvec4(0.5));
}
