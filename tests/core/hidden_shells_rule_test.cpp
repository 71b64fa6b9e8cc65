// When a frame may clip the shells hidden behind a closed mesh, and how far
// (fur/render/hidden_shells.hpp), worked by hand.

#include <fur/render/hidden_shells.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

TEST(HiddenShellRule, TheClipLeavesEveryFaceTurnedLessThan30DegreesPastEdgeOn)
{
    // Normals on their faces: clip at n.v < -0.5 (120 degrees from the eye).
    EXPECT_NEAR(fur::hiddenShellClipFacing(0.0), 0.5, 1e-15);
    // Normals up to 30 degrees off: clip only past 150 degrees, n.v < -cos 30.
    EXPECT_NEAR(fur::hiddenShellClipFacing(glm::radians(30.0)), std::sqrt(3.0) / 2.0, 1e-15);
    // A smooth-shaded cube's corners, 54.7 degrees off: past 174.7 degrees.
    const double cube = std::acos(1.0 / std::sqrt(3.0));
    EXPECT_NEAR(fur::hiddenShellClipFacing(cube), std::cos(glm::radians(60.0) - cube), 1e-15);
    EXPECT_LT(fur::hiddenShellClipFacing(cube), 1.0);
    // 60 degrees or more: nothing there is certain to face away, never clipped.
    EXPECT_EQ(fur::hiddenShellClipFacing(glm::radians(60.0)), 1.0);
    EXPECT_EQ(fur::hiddenShellClipFacing(glm::radians(90.0)), 1.0);
}

TEST(HiddenShellRule, EachConditionAloneSwitchesItOff)
{
    fur::HiddenShellScene scene;
    scene.clippableMesh = true;
    scene.eyeOutsideFur = true;
    ASSERT_TRUE(fur::hiddenShellsClippable(scene));
    const auto without = [&](auto change) {
        fur::HiddenShellScene s = scene;
        change(s);
        return fur::hiddenShellsClippable(s);
    };
    EXPECT_FALSE(without([](auto& s) { s.clippableMesh = false; }));
    EXPECT_FALSE(without([](auto& s) { s.posed = true; }));
    EXPECT_FALSE(without([](auto& s) { s.bent = true; }));
    EXPECT_FALSE(without([](auto& s) { s.eyeOutsideFur = false; }));
    EXPECT_FALSE(without([](auto& s) { s.depthTested = false; }));
    // Fur up to 3 times the tightest bend's radius long; a NaN never clips.
    EXPECT_TRUE(without([](auto& s) { s.bendRadius = 2.0, s.furLength = 6.0; }));
    EXPECT_FALSE(without([](auto& s) { s.bendRadius = 2.0, s.furLength = 6.01; }));
    EXPECT_FALSE(without([](auto& s) { s.bendRadius = 2.0, s.furLength = std::nan(""); }));
    EXPECT_TRUE(
        without([](auto& s) { s.bendRadius = std::numeric_limits<double>::infinity(), s.furLength = 1e9; }));
    // An uneven scale turns normals against their faces; a turn, a mirror
    // and one scale on every axis keep every angle.
    EXPECT_FALSE(without([](auto& s) { s.model = glm::dmat3(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0); }));
    EXPECT_FALSE(without([](auto& s) { s.model = glm::dmat3(1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0); }));
    EXPECT_FALSE(without([](auto& s) { s.model = glm::dmat3(0.0); }));
    const glm::dmat3 turned(glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(1.0, 2.0, 3.0)));
    EXPECT_TRUE(without([&](auto& s) { s.model = 40.0 * turned; }));
    EXPECT_TRUE(without(
        [&](auto& s) { s.model = turned * glm::dmat3(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0); }));
}
