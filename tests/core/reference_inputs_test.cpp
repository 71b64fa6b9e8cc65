// What the reference derives from the frame by its own code (the camera's
// matrices, the lights' directions, the colour ramp, the triplanar shares),
// on cases worked by hand: not against the renderer's code, which it judges.

#include "reference/reference_camera.hpp"
#include "reference/reference_ramp.hpp"
#include "reference/reference_triplanar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

glm::dvec3 clipToNdc(const glm::dvec4& c)
{
    return glm::dvec3(c) / c.w;
}

} // namespace

TEST(ReferenceRamp, TwoStopsInterpolateAsTheDemo)
{
    fur::ColourRamp ramp = fur::ColourRamp::twoStop({0.0, 0.0, 0.0, 1.0}, {1.0, 0.5, 2.0, 0.0});
    const glm::dvec4 quarter = fur::reference::rampColour(ramp, 0.25);
    EXPECT_DOUBLE_EQ(quarter.r, 0.25);
    EXPECT_DOUBLE_EQ(quarter.g, 0.125);
    EXPECT_DOUBLE_EQ(quarter.b, 0.5);
    EXPECT_DOUBLE_EQ(quarter.a, 0.75);
    ramp.interpolation = fur::RampInterpolation::Smooth; // 3 t^2 - 2 t^3 = 0.15625
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, 0.25).r, 0.15625);
    ramp.interpolation = fur::RampInterpolation::Constant;
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, 0.99).r, 0.0);
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, 1.0).r, 1.0);
}

TEST(ReferenceRamp, EndsHoldTiesJumpAndOrderDoesNotMatter)
{
    const glm::dvec4 a{0.1, 0, 0, 1}, b{0.2, 0, 0, 1}, c{0.3, 0, 0, 1}, d{0.4, 0, 0, 1};
    fur::ColourRamp ramp{{{1.0, d}, {0.5, b}, {0.2, a}, {0.5, c}}, fur::RampInterpolation::Linear};
    // Sorted: a at 0.2, b then c at 0.5 (list order), d at 1.
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, 0.0).r, 0.1);   // below the first: a
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, 0.35).r, 0.15); // halfway from a to b
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, 0.5).r, 0.3);   // at the tie: the last of them, c
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, 0.75).r, 0.35); // halfway from c to d
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, 2.0).r, 0.4);
    EXPECT_DOUBLE_EQ(fur::reference::rampColour(ramp, std::numeric_limits<double>::quiet_NaN()).r, 0.1);
    EXPECT_EQ(fur::reference::rampColour({}, 0.5), glm::dvec4(1.0));
}

TEST(ReferenceCamera, ViewAndProjectionPutTheClipPlanesAtMinusAndPlusW)
{
    fur::Camera camera;
    camera.eye = {0.0, 0.0, 10.0};
    camera.target = {0.0, 0.0, 0.0};
    camera.up = {0.0, 1.0, 0.0};
    camera.fovYDegrees = 90.0;
    camera.nearPlane = 1.0;
    camera.farPlane = 100.0;
    const glm::dmat4 view = fur::reference::viewMatrix(camera);
    const glm::dvec4 origin = view * glm::dvec4(0.0, 0.0, 0.0, 1.0);
    EXPECT_NEAR(origin.z, -10.0, 1e-12); // 10 in front of the eye, down -Z
    const glm::dvec4 right = view * glm::dvec4(1.0, 0.0, 0.0, 1.0);
    EXPECT_NEAR(right.x, 1.0, 1e-12);
    const glm::dmat4 mvp = fur::reference::projectionMatrix(camera, 2.0) * view;
    EXPECT_NEAR(clipToNdc(mvp * glm::dvec4(0.0, 0.0, 9.0, 1.0)).z, -1.0, 1e-12);  // the near plane
    EXPECT_NEAR(clipToNdc(mvp * glm::dvec4(0.0, 0.0, -90.0, 1.0)).z, 1.0, 1e-12); // the far plane
    // 90 degrees: at 10 away the view is 20 high, and twice as wide at aspect 2.
    EXPECT_NEAR(clipToNdc(mvp * glm::dvec4(0.0, 10.0, 0.0, 1.0)).y, 1.0, 1e-12);
    EXPECT_NEAR(clipToNdc(mvp * glm::dvec4(20.0, 0.0, 0.0, 1.0)).x, 1.0, 1e-12);
}

TEST(ReferenceCamera, WorldAndCameraLightsPointWhereTheirAnglesSay)
{
    fur::Camera camera;
    camera.eye = {0.0, -5.0, 0.0};
    camera.target = {0.0, 0.0, 0.0};
    camera.up = {0.0, 0.0, 1.0};
    fur::DirectionalLight light;
    light.space = fur::LightSpace::World;
    light.azimuthDegrees = 90.0;
    light.elevationDegrees = 0.0;
    const glm::dvec3 world = fur::reference::towardsLight(light, camera, glm::dmat3(1.0));
    EXPECT_NEAR(world.x, 0.0, 1e-12);
    EXPECT_NEAR(world.y, 1.0, 1e-12);
    // A camera light at 0, 0 comes from the eye; at azimuth 90 from the view's right (+X here).
    light.space = fur::LightSpace::Camera;
    light.azimuthDegrees = 0.0;
    const glm::dvec3 fromEye = fur::reference::towardsLight(light, camera, glm::dmat3(1.0));
    EXPECT_NEAR(fromEye.y, -1.0, 1e-12);
    light.azimuthDegrees = 90.0;
    EXPECT_NEAR(fur::reference::towardsLight(light, camera, glm::dmat3(1.0)).x, 1.0, 1e-12);
    light.azimuthDegrees = 0.0;
    light.elevationDegrees = 90.0; // straight above in the view: its up, +Z
    EXPECT_NEAR(fur::reference::towardsLight(light, camera, glm::dmat3(1.0)).z, 1.0, 1e-12);
}

TEST(ReferenceTriplanar, SharesWorkedByHand)
{
    using fur::reference::triplanarWeights;
    // An axis normal: its own plane alone, whatever its length or sign.
    const glm::dvec3 down = triplanarWeights({0.0, 0.0, -2.0}, 4.0);
    EXPECT_DOUBLE_EQ(down.z, 1.0);
    EXPECT_DOUBLE_EQ(down.x + down.y, 0.0);
    // Halfway between x and y: half each, the cutoff taken from both alike.
    const glm::dvec3 half = triplanarWeights({1.0, -1.0, 0.0}, 4.0);
    EXPECT_NEAR(half.x, 0.5, 1e-15);
    EXPECT_NEAR(half.y, 0.5, 1e-15);
    EXPECT_EQ(half.z, 0.0);
    // (3, 4, 0) / 5 at sharpness 1: 0.6 and 0.8 over 1.4 are 3/7 and 4/7;
    // less 0.05 each, over 1 - 0.1: (3/7 - 0.05) / 0.9 and (4/7 - 0.05) / 0.9.
    const glm::dvec3 linear = triplanarWeights({3.0, 4.0, 0.0}, 1.0);
    EXPECT_NEAR(linear.x, (3.0 / 7.0 - 0.05) / 0.9, 1e-15);
    EXPECT_NEAR(linear.y, (4.0 / 7.0 - 0.05) / 0.9, 1e-15);
    // At sharpness 4: 0.1296 and 0.4096 over 0.5392, then as above.
    const glm::dvec3 sharp = triplanarWeights({3.0, 4.0, 0.0}, 4.0);
    EXPECT_NEAR(sharp.x, (0.1296 / 0.5392 - 0.05) / 0.9, 1e-15);
    EXPECT_NEAR(sharp.y, (0.4096 / 0.5392 - 0.05) / 0.9, 1e-15);
    // (1, 2, 6) / sqrt(41) at sharpness 2: 1, 4 and 36 over 41; x's 1/41
    // is under the cutoff and gives way: y (4/41 - 0.05), z (36/41 - 0.05)
    // over their sum 40/41 - 0.1.
    const glm::dvec3 corner = triplanarWeights({1.0, 2.0, 6.0}, 2.0);
    EXPECT_EQ(corner.x, 0.0);
    EXPECT_NEAR(corner.y, (4.0 / 41.0 - 0.05) / (40.0 / 41.0 - 0.1), 1e-15);
    EXPECT_NEAR(corner.z, (36.0 / 41.0 - 0.05) / (40.0 / 41.0 - 0.1), 1e-15);
    // No normal: a third each.
    const glm::dvec3 none = triplanarWeights(glm::dvec3(0.0), 4.0);
    EXPECT_DOUBLE_EQ(none.x, 1.0 / 3.0);
}

TEST(ReferenceTriplanar, EachPlaneReadsTheTwoAxesAcrossIt)
{
    using fur::reference::planeCoordinates;
    const glm::dvec3 p{1.0, 2.0, 3.0};
    EXPECT_EQ(planeCoordinates(p, 0), glm::dvec2(2.0, 3.0));
    EXPECT_EQ(planeCoordinates(p, 1), glm::dvec2(1.0, 3.0));
    EXPECT_EQ(planeCoordinates(p, 2), glm::dvec2(1.0, 2.0));
}
