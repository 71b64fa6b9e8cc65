// Skins, morph targets and animation clips from glTF: the importer's rig
// and its poses, checked against cases worked by hand (the scenes are
// written by furtest/test_meshes.cpp, whose header states their layout).

#include <fur/base/error.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/pose.hpp>
#include <fur/mesh/rig.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/render/fur_scale.hpp>

#include "furtest/gltf_writer.hpp"
#include "furtest/test_meshes.hpp"
#include "furtest/test_support.hpp"
#include "reference/reference_deformation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace {

using testing::AllOf;
using testing::Contains;
using testing::HasSubstr;
constexpr double kPi = 3.14159265358979323846;

// Where vertex v of `mesh` lands in `pose`: the palette blended by hand
// from the influences, in double (no morphs).
glm::dvec3 skinnedByHand(const fur::Mesh& mesh, const fur::Pose& pose, std::size_t v)
{
    glm::dvec3 p(0.0);
    const fur::SkinInfluences& in = mesh.deformation.influences[v];
    for (int k = 0; k < fur::kMaxInfluences; ++k)
        p += double(in.weights[std::size_t(k)]) * glm::dvec3(pose.palette[in.joints[std::size_t(k)]] *
                                                             glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
    return p;
}

// A stored vertex at `p` (the importer orders vertices by first use).
std::size_t vertexNear(const fur::Mesh& mesh, glm::vec3 p)
{
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
        if (glm::length(mesh.positions[v] - p) < 1e-6f)
            return v;
    ADD_FAILURE() << "no vertex at " << p.x << ", " << p.y << ", " << p.z;
    return 0;
}

// The tube's vertex at height y at +Z (x = 0, z = r).
std::size_t vertexAt(const fur::Mesh& mesh, float y)
{
    return vertexNear(mesh, {0.0f, y, 0.25f});
}

class Rig : public testing::Test {
protected:
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(Rig, SkinnedMeshKeepsItsBoundShapeAndIgnoresItsNodeTransform)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    // The node's 0.0254 scale and quarter turn would make the tube 5 cm long
    // and lying along z; glTF says the joints place it.
    const fur::Bounds stored = im.mesh.bounds();
    EXPECT_NEAR(stored.size().y, 2.0, 1e-6);
    EXPECT_NEAR(stored.size().x, 0.5, 1e-6);
    ASSERT_TRUE(im.mesh.deformation.skinned());
    EXPECT_EQ(im.mesh.deformation.paletteSize, 2u);
    EXPECT_EQ(im.mesh.up, glm::vec3(0.0f, 1.0f, 0.0f));
    // The rest pose is the bind pose: every vertex where it was stored.
    const fur::Pose rest = im.rig.pose(-1, 0.0);
    for (std::size_t v = 0; v < im.mesh.vertexCount(); v += 7) {
        const glm::dvec3 p = skinnedByHand(im.mesh, rest, v);
        EXPECT_NEAR(glm::length(p - glm::dvec3(im.mesh.positions[v])), 0.0, 1e-6) << v;
    }
    const fur::Bounds posed = fur::DeformationBounds(im.mesh).at(rest);
    EXPECT_NEAR(posed.size().y, 2.0, 1e-6);
}

TEST_F(Rig, AJointTurned90DegreesMovesAFullyWeightedVertexToTheRotatedPlace)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    const int bend = *im.rig.findClip("Bend");
    // At 1 s the elbow (at y = 1) is turned 90 degrees about +Z. The tip
    // vertex (0, 2, r) is 1 above the elbow: (x, y) -> (-y, x) about it puts
    // it at (-1, 1, r).
    const fur::Pose pose = im.rig.pose(bend, 1.0);
    const std::size_t tip = vertexAt(im.mesh, 2.0f);
    const glm::dvec3 p = skinnedByHand(im.mesh, pose, tip);
    EXPECT_NEAR(p.x, -1.0, 1e-6);
    EXPECT_NEAR(p.y, 1.0, 1e-6);
    EXPECT_NEAR(p.z, 0.25, 1e-6);
    // A vertex below the blend (y = 0.5) follows the root alone: unmoved.
    const std::size_t low = vertexAt(im.mesh, 0.5f);
    EXPECT_NEAR(glm::length(skinnedByHand(im.mesh, pose, low) - glm::dvec3(0.0, 0.5, 0.25)), 0.0, 1e-6);
    // The reference's own skinning agrees, and turns the tip's normal
    // (0, 0, 1) not at all (the turn is about z) but a side one's (1, 0, 0) to (0, 1, 0).
    const fur::reference::PosedVertices posed = fur::reference::poseVertices(im.mesh, pose);
    EXPECT_NEAR(glm::length(posed.positions[tip] - glm::dvec3(-1.0, 1.0, 0.25)), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(posed.normals[tip] - glm::dvec3(0.0, 0.0, 1.0)), 0.0, 1e-6);
    const std::size_t side = vertexNear(im.mesh, {0.25f, 2.0f, 0.0f}); // a quarter turn round: normal +X
    ASSERT_NEAR(im.mesh.normals[side].x, 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(posed.normals[side] - glm::dvec3(0.0, 1.0, 0.0)), 0.0, 1e-6);
    // The bounds enclose the bent tube.
    const fur::Bounds b = fur::DeformationBounds(im.mesh).at(pose);
    for (const glm::dvec3& q : posed.positions)
        for (int c = 0; c < 3; ++c) {
            EXPECT_GE(q[c], b.min[c] - 1e-9);
            EXPECT_LE(q[c], b.max[c] + 1e-9);
        }
}

TEST_F(Rig, ReadsEveryJointAndWeightEncodingAndBothSets)
{
    const fur::ImportedMesh reference =
        fur::importGltf(furtest::writeBendingCylinder(m_dir.file("float.gltf"), {5126, 5126, false, 0}));
    const fur::Pose pose = reference.rig.pose(*reference.rig.findClip("Bend"), 0.7);
    const std::size_t mid = vertexAt(reference.mesh, 1.0f); // weights 0.5 / 0.5
    const glm::dvec3 expected = skinnedByHand(reference.mesh, pose, mid);
    struct Case {
        int joints, weights;
        bool second;
        double tolerance; // quantised weights move the vertex by up to half a step
    };
    for (const Case c : {Case{5121, 5121, false, 2e-3}, Case{5123, 5123, false, 2e-5},
                         Case{5121, 5126, true, 1e-6}, Case{5126, 5123, true, 2e-5}}) {
        SCOPED_TRACE(std::to_string(c.joints) + " " + std::to_string(c.weights) + (c.second ? " set 1" : ""));
        const fur::ImportedMesh im = fur::importGltf(
            furtest::writeBendingCylinder(m_dir.file("case.gltf"), {c.joints, c.weights, c.second, 0}));
        ASSERT_TRUE(im.mesh.deformation.skinned());
        const fur::SkinInfluences& in = im.mesh.deformation.influences[mid];
        double sum = 0.0;
        for (const float w : in.weights)
            sum += w;
        EXPECT_NEAR(sum, 1.0, 1e-6); // renormalised
        EXPECT_NEAR(glm::length(skinnedByHand(im.mesh, pose, mid) - expected), 0.0, c.tolerance);
    }
}

TEST_F(Rig, AtLeast256JointsReachThePalette)
{
    const fur::ImportedMesh im =
        fur::importGltf(furtest::writeBendingCylinder(m_dir.file("many.gltf"), {5123, 5126, false, 300}));
    EXPECT_EQ(im.mesh.deformation.paletteSize, 302u);
    const fur::Pose pose = im.rig.pose(*im.rig.findClip("Bend"), 1.0);
    const std::size_t tip = vertexAt(im.mesh, 2.0f);
    EXPECT_EQ(im.mesh.deformation.influences[tip].joints[1], 301);
    EXPECT_NEAR(glm::length(skinnedByHand(im.mesh, pose, tip) - glm::dvec3(-1.0, 1.0, 0.25)), 0.0, 1e-6);
}

TEST_F(Rig, LinearRotationTakesTheShortWay)
{
    // q and -q are the same rotation: from the identity to -(90 degrees
    // about z) the short way passes 45 degrees, not -135.
    fur::AnimationChannel c;
    c.property = fur::AnimatedProperty::Rotation;
    c.components = 4;
    c.times = {0.0, 1.0};
    const double s = std::sin(kPi / 4), co = std::cos(kPi / 4);
    c.values = {0, 0, 0, 1, 0, 0, -s, -co};
    const std::vector<double> q = c.sample(0.5);
    const double sign = q[3] < 0.0 ? -1.0 : 1.0;
    EXPECT_NEAR(sign * q[2], std::sin(kPi / 8), 1e-12);
    EXPECT_NEAR(sign * q[3], std::cos(kPi / 8), 1e-12);
    // And at a quarter, 22.5 degrees: a slerp, not a normalised lerp.
    const std::vector<double> quarter = c.sample(0.25);
    EXPECT_NEAR(std::abs(quarter[2]), std::sin(kPi / 16), 1e-12);
}

TEST_F(Rig, CubicSplineMatchesTheHermiteFormulaAtTheMidpoint)
{
    // Translation keys 0 and 2 s: v0 = (1, 0, 0), v1 = (3, 2, 0); out-tangent
    // of key 0 b0 = (0, 4, 0), in-tangent of key 1 a1 = (2, 0, 6).
    // p(1/2) = v0/2 + span b0/8 + v1/2 - span a1/8 with span 2
    //        = (0.5, 0, 0) + (0, 1, 0) + (1.5, 1, 0) - (0.5, 0, 1.5) = (1.5, 2, -1.5).
    fur::AnimationChannel c;
    c.property = fur::AnimatedProperty::Translation;
    c.interpolation = fur::Interpolation::CubicSpline;
    c.components = 3;
    c.times = {0.0, 2.0};
    c.values = {9, 9, 9, 1, 0, 0, 0, 4, 0, /* key 1: */ 2, 0, 6, 3, 2, 0, 9, 9, 9};
    const std::vector<double> p = c.sample(1.0);
    EXPECT_NEAR(p[0], 1.5, 1e-12);
    EXPECT_NEAR(p[1], 2.0, 1e-12);
    EXPECT_NEAR(p[2], -1.5, 1e-12);
    // The ends are the values themselves (tangents 9 never leak in).
    EXPECT_EQ(c.sample(0.0), (std::vector<double>{1, 0, 0}));
    EXPECT_EQ(c.sample(5.0), (std::vector<double>{3, 2, 0}));

    // The file's CUBICSPLINE rotation: in, value, out per key read in that
    // order, the result renormalised.
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    const fur::AnimationClip& sway = im.rig.clips[std::size_t(*im.rig.findClip("Sway"))];
    ASSERT_EQ(sway.channels.size(), 1u);
    EXPECT_EQ(sway.channels[0].interpolation, fur::Interpolation::CubicSpline);
    const std::vector<double> q = sway.channels[0].sample(0.5);
    // Raw Hermite z and w at s = 1/2, span 1, tangents z = 0.2, w = 0:
    // z = sin15/2 + 0.2/8 - 0.2/8, w = 1/2 + cos15/2; then normalised.
    const double z = std::sin(kPi / 12) / 2, w = 0.5 + std::cos(kPi / 12) / 2;
    const double len = std::sqrt(z * z + w * w);
    EXPECT_NEAR(q[2], z / len, 1e-6);
    EXPECT_NEAR(q[3], w / len, 1e-6);
}

TEST_F(Rig, StepHoldsEachKeyUntilTheNext)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    const int hop = *im.rig.findClip("Hop");
    const auto rootHeight = [&](double t) { return im.rig.worldTransforms(hop, t)[1][3].y; };
    EXPECT_DOUBLE_EQ(rootHeight(0.49), 0.0);
    EXPECT_NEAR(rootHeight(0.5), 0.5, 1e-7);
    EXPECT_NEAR(rootHeight(0.99), 0.5, 1e-7);
    // Held rather than looped, the end is the last key (looped it is the first).
    EXPECT_DOUBLE_EQ(im.rig.worldTransforms(hop, 1.0, fur::Rig::Playback::Hold)[1][3].y, 0.0);
    EXPECT_NEAR(im.rig.worldTransforms(hop, 1.5, fur::Rig::Playback::Hold)[1][3].y, 0.0, 1e-12);
    const int bend = *im.rig.findClip("Bend");
    // Bend's last key is the identity again: held at 2 s the elbow is straight.
    EXPECT_NEAR(im.rig.pose(bend, 2.0, fur::Rig::Playback::Hold).palette[1][0][0], 1.0, 1e-12);
    EXPECT_NE(im.rig.pose(bend, 1.0, fur::Rig::Playback::Hold), im.rig.pose(bend, 0.0));
    // The elbow is the root's child: it hops with it.
    EXPECT_NEAR(im.rig.worldTransforms(hop, 0.75)[2][3].y, 1.5, 1e-7);
}

TEST_F(Rig, ClipTimeWrapsPerClipInDouble)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    const int bend = *im.rig.findClip("Bend");
    const int hop = *im.rig.findClip("Hop");
    EXPECT_DOUBLE_EQ(im.rig.clips[std::size_t(bend)].duration, 2.0);
    EXPECT_DOUBLE_EQ(im.rig.clips[std::size_t(hop)].duration, 1.0);
    // Days into a session the loop is where it was in its first seconds.
    const double days = 86400.0 * 3;
    EXPECT_NEAR(im.rig.wrappedTime(bend, days + 0.25), 0.25, 1e-9);
    EXPECT_NEAR(im.rig.wrappedTime(hop, days + 1.75), 0.75, 1e-9);
    EXPECT_NEAR(im.rig.wrappedTime(bend, -0.5), 1.5, 1e-12);
    EXPECT_EQ(im.rig.pose(bend, 1.0), im.rig.pose(bend, 5.0));
    EXPECT_EQ(im.rig.findClip("1"), std::optional<int>(1));
    EXPECT_EQ(im.rig.findClip("Nope"), std::nullopt);
    EXPECT_EQ(im.rig.findClip("7"), std::nullopt);
}

TEST_F(Rig, MorphTargetsTakeTheMeshWeightsAndTheAnimatedOnes)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeMorphingPlane(m_dir.file("plane.gltf")));
    ASSERT_TRUE(im.mesh.deformation.morphed());
    EXPECT_FALSE(im.mesh.deformation.skinned());
    EXPECT_EQ(im.mesh.deformation.morphWeightCount, 8u);
    ASSERT_EQ(im.parts.size(), 1u);
    EXPECT_EQ(im.parts[0].morphTargets, 8u);
    const fur::Pose rest = im.rig.pose(-1, 0.0);
    EXPECT_EQ(rest.morphWeights, (std::vector<double>{0.5, 0, 0, 0, 0, 0, 0, 0}));
    // Halfway between key 0 ((k mod 3) / 2) and key 1 (((k + 1) mod 3) / 2).
    const fur::Pose half = im.rig.pose(0, 0.5);
    for (int k = 0; k < 8; ++k)
        EXPECT_NEAR(half.morphWeights[std::size_t(k)], 0.5 * ((k % 3) / 2.0 + ((k + 1) % 3) / 2.0), 1e-7)
            << k;
    // Target 0's bump centre (0.6, 0) rises by weight x 0.4; the reference's
    // morphing agrees, and tilts the normal by the stored delta.
    std::size_t centre = 0;
    for (std::size_t v = 0; v < im.mesh.vertexCount(); ++v)
        if (std::abs(im.mesh.positions[v].x - 0.625f) < 1e-6f && std::abs(im.mesh.positions[v].z) < 1e-6f)
            centre = v;
    fur::Pose only0 = rest;
    only0.morphWeights = {1, 0, 0, 0, 0, 0, 0, 0};
    const fur::reference::PosedVertices p = fur::reference::poseVertices(im.mesh, only0);
    const double expected = 0.4 * std::exp(-(0.025 * 0.025) / (0.35 * 0.35));
    EXPECT_NEAR(p.positions[centre].y, expected, 1e-6);
    EXPECT_NEAR(glm::length(p.normals[centre]), 1.0, 1e-12);
    const fur::Bounds b = fur::DeformationBounds(im.mesh).at(only0);
    EXPECT_GE(b.max.y, expected);
    EXPECT_LE(b.max.y, 0.4 + 1e-6);
}

TEST_F(Rig, AnimatedNodesMoveTheirMeshesRigidly)
{
    furtest::Gltf g;
    const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    g.meshNode({{"attributes", {{"POSITION", g.floats(quad, "VEC3", 3)}}},
                {"indices", g.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, furtest::kUShort)}},
               {{"name", "Door"}, {"translation", {5.0, 0.0, 0.0}}});
    const int times = g.floats({0, 1}, "SCALAR", 1);
    const int values = g.floats({5, 0, 0, 5, 3, 0}, "VEC3", 3);
    g.push("animations",
           {{"name", "Lift"},
            {"samplers", {{{"input", times}, {"output", values}}}},
            {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}});
    const fur::ImportedMesh im = fur::importGltf(g.write(m_dir.file("door.gltf")));
    ASSERT_TRUE(im.mesh.deformation.skinned());
    EXPECT_EQ(im.mesh.positions[1], glm::vec3(1, 0, 0)); // the node's own space
    const fur::Pose pose = im.rig.pose(0, 0.5);
    EXPECT_NEAR(glm::length(skinnedByHand(im.mesh, pose, 1) - glm::dvec3(6.0, 1.5, 0.0)), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(skinnedByHand(im.mesh, im.rig.pose(-1, 0.0), 1) - glm::dvec3(6.0, 0.0, 0.0)), 0.0,
                1e-9);
}

TEST_F(Rig, BadSkinsKeepTheRestPoseWithAWarningThatNamesThem)
{
    // A joint index past the joint list.
    {
        furtest::json doc =
            furtest::json::parse(furtest::readFile(furtest::writeBendingCylinder(m_dir.file("ok.gltf"))));
        doc["skins"][0]["joints"] = {1}; // only the root: index 1 is past the list
        doc["skins"][0].erase("inverseBindMatrices");
        furtest::writeFile(m_dir.file("short.gltf"), doc.dump());
        const fur::ImportedMesh im = fur::importGltf(m_dir.file("short.gltf"));
        EXPECT_FALSE(im.mesh.deformation.skinned());
        EXPECT_THAT(im.warnings, Contains(AllOf(HasSubstr("joint index 1"), HasSubstr("rest pose"))));
        // Placed by its node, as before skins were read: 0.0254 of the size.
        EXPECT_NEAR(im.mesh.bounds().size().z, 2.0 * 0.0254, 1e-6);
    }
    // A joint that is not a node.
    {
        furtest::json doc = furtest::json::parse(furtest::readFile(m_dir.file("ok.gltf")));
        doc["skins"][0]["joints"] = {1, 40};
        furtest::writeFile(m_dir.file("ghost.gltf"), doc.dump());
        const fur::ImportedMesh im = fur::importGltf(m_dir.file("ghost.gltf"));
        EXPECT_FALSE(im.mesh.deformation.skinned());
        EXPECT_THAT(im.warnings, Contains(AllOf(HasSubstr("skin 0 'Rig'"), HasSubstr("node 40"),
                                                HasSubstr("does not exist"))));
    }
    // Weights summing to 0: every weight of the file zeroed.
    {
        furtest::Gltf g;
        const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        g.meshNode(
            {{"attributes",
              {{"POSITION", g.floats(quad, "VEC3", 3)},
               {"JOINTS_0", g.accessor(g.view(std::vector<std::uint8_t>(16, 0)), furtest::kUByte, 4, "VEC4")},
               {"WEIGHTS_0", g.floats(std::vector<float>(16, 0.0f), "VEC4", 4)}}},
             {"indices", g.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, furtest::kUShort)}},
            {{"skin", 0}});
        g.push("nodes", {{"name", "Bone"}});
        g.doc["scenes"][0]["nodes"].push_back(1);
        g.push("skins", {{"joints", {1}}});
        const fur::ImportedMesh im = fur::importGltf(g.write(m_dir.file("zero.gltf")));
        EXPECT_FALSE(im.mesh.deformation.skinned());
        EXPECT_THAT(im.warnings, Contains(HasSubstr("weights that sum to 0 at vertex 0")));
    }
}

TEST_F(Rig, NonFiniteWeightsAreAnErrorNamingTheAccessor)
{
    furtest::Gltf g;
    const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    std::vector<float> weights(16, 0.0f);
    weights[0] = weights[4] = weights[8] = 1.0f;
    weights[12] = std::nanf("");
    g.meshNode(
        {{"attributes",
          {{"POSITION", g.floats(quad, "VEC3", 3)},
           {"JOINTS_0", g.accessor(g.view(std::vector<std::uint8_t>(16, 0)), furtest::kUByte, 4, "VEC4")},
           {"WEIGHTS_0", g.floats(weights, "VEC4", 4)}}},
         {"indices", g.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, furtest::kUShort)}},
        {{"skin", 0}});
    g.push("nodes", {{"name", "Bone"}});
    g.doc["scenes"][0]["nodes"].push_back(1);
    g.push("skins", {{"joints", {1}}});
    const std::string path = g.write(m_dir.file("nan.gltf"));
    try {
        fur::importGltf(path);
        FAIL() << "no error";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), AllOf(HasSubstr("nan.gltf"), HasSubstr("WEIGHTS_0"), HasSubstr("not finite")));
    }
}

// A skinned mesh whose UVs mirror across a seam, as a character's two
// halves share one half of the texture: MikkTSpace splits the seam's
// vertices (two groups of opposite handedness), and each copy keeps the
// skin of the vertex it was made from (a fox exported from Blender failed
// to import: "6433 skin influences for 6688 positions").
TEST_F(Rig, TangentSeamsSplitASkinnedMeshWithItsInfluences)
{
    furtest::Gltf g;
    // Six vertices: x = -1, 0, 1 at y = 0 and 1, u = |x|, v = y, all facing +Z.
    const std::vector<float> positions = {-1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 1, 0, 0, 1, 0, 1, 1, 0};
    const std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::vector<float> uvs = {1, 0, 0, 0, 1, 0, 1, 1, 0, 1, 1, 1};
    // Joint 1's weight (x + 1) / 2, joint 0 the rest: 0.5 each on the seam.
    std::vector<std::uint8_t> joints;
    std::vector<float> weights;
    for (int v = 0; v < 6; ++v) {
        const float w = (positions[std::size_t(v) * 3] + 1.0f) / 2.0f;
        joints.insert(joints.end(), {0, 1, 0, 0});
        weights.insert(weights.end(), {1.0f - w, w, 0.0f, 0.0f});
    }
    g.meshNode({{"attributes",
                 {{"POSITION", g.floats(positions, "VEC3", 3)},
                  {"NORMAL", g.floats(normals, "VEC3", 3)},
                  {"TEXCOORD_0", g.floats(uvs, "VEC2", 2)},
                  {"JOINTS_0", g.accessor(g.view(joints), furtest::kUByte, 6, "VEC4")},
                  {"WEIGHTS_0", g.floats(weights, "VEC4", 4)}}},
                {"indices", g.indices(std::vector<std::uint16_t>{0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4},
                                      furtest::kUShort)}},
               {{"skin", 0}});
    g.push("nodes", {{"name", "Left"}});
    g.push("nodes", {{"name", "Right"}});
    g.doc["scenes"][0]["nodes"].push_back(1);
    g.doc["scenes"][0]["nodes"].push_back(2);
    g.push("skins", {{"joints", {1, 2}}});
    const fur::ImportedMesh im = fur::importGltf(g.write(m_dir.file("seam.gltf")));
    const fur::Mesh& m = im.mesh;
    ASSERT_EQ(m.vertexCount(), 8u); // the seam's two vertices, once per side
    ASSERT_EQ(m.deformation.influences.size(), m.vertexCount());
    int onSeam = 0;
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        const float w = (m.positions[i].x + 1.0f) / 2.0f;
        EXPECT_NEAR(m.deformation.influences[i].weights[0] + m.deformation.influences[i].weights[1], 1.0f,
                    1e-6f);
        // Joint 1's weight where the vertex is, whichever side's copy it is
        // (palette entry k is the skin's joint k).
        for (int s = 0; s < fur::kMaxInfluences; ++s) {
            const fur::SkinInfluences& in = m.deformation.influences[i];
            const std::size_t k = std::size_t(s);
            if (in.weights[k] > 0.0f) {
                EXPECT_NEAR(in.weights[k], in.joints[k] == 1 ? w : 1.0f - w, 1e-6f) << i;
            }
        }
        onSeam += m.positions[i].x == 0.0f;
    }
    EXPECT_EQ(onSeam, 4);
}

TEST_F(Rig, UnusableChannelsAreSkippedWithAWarning)
{
    furtest::json doc =
        furtest::json::parse(furtest::readFile(furtest::writeBendingCylinder(m_dir.file("ok.gltf"))));
    doc["animations"][0]["channels"][0]["target"]["node"] = 77; // not a node
    doc["animations"][2]["channels"][0]["target"]["path"] = "colour";
    furtest::writeFile(m_dir.file("bad.gltf"), doc.dump());
    const fur::ImportedMesh im = fur::importGltf(m_dir.file("bad.gltf"));
    EXPECT_THAT(im.warnings,
                Contains(AllOf(HasSubstr("animation 0 'Bend' channel 0"), HasSubstr("node 77"))));
    EXPECT_THAT(im.warnings, Contains(AllOf(HasSubstr("'Hop'"), HasSubstr("'colour'"))));
    ASSERT_EQ(im.rig.clips.size(), 1u); // only Sway is left
    EXPECT_EQ(im.rig.clips[0].name, "Sway");
}

TEST_F(Rig, APoseThatDoesNotFitTheMeshIsRejected)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    fur::Pose pose = im.rig.pose(-1, 0.0);
    EXPECT_NO_THROW(fur::validatePose(im.mesh, pose, "test"));
    pose.palette.pop_back();
    EXPECT_THROW(fur::validatePose(im.mesh, pose, "test"), fur::Error);
    pose = im.rig.pose(-1, 0.0);
    pose.palette[0][3][1] = std::nan("");
    EXPECT_THROW(fur::validatePose(im.mesh, pose, "test"), fur::Error);
    EXPECT_NO_THROW(fur::validatePose(im.mesh, fur::Pose{}, "test"));
}

TEST(FurScale, FitIsOneOnTheDemoBoxAndRealSizeReadsTheUnit)
{
    const fur::Mesh box = fur::makeRoundedBox();
    EXPECT_NEAR(fur::FurScale{}.resolve(box), 1.0, 1e-12);
    // The built-in shapes are in preset units: real size is 1, and their default.
    EXPECT_EQ(fur::defaultFurScale(box).mode, fur::FurScale::Mode::RealSize);
    EXPECT_DOUBLE_EQ(fur::defaultFurScale(box).resolve(box), 1.0);
    // A glTF mesh is in metres: a preset unit (1 cm) is 0.01 of its units.
    fur::Mesh metres = box;
    metres.unitMetres = 1.0;
    EXPECT_DOUBLE_EQ((fur::FurScale{fur::FurScale::Mode::RealSize, 1.0}).resolve(metres), 0.01);
    EXPECT_EQ(fur::defaultFurScale(metres).mode, fur::FurScale::Mode::Fit);
    // Fit follows the bounding sphere: a mesh half the size gets half the scale.
    for (glm::vec3& p : metres.positions)
        p *= 0.5f;
    EXPECT_NEAR(fur::FurScale{}.resolve(metres), 0.5, 1e-6);
    EXPECT_EQ(fur::parseFurScale("fit")->mode, fur::FurScale::Mode::Fit);
    EXPECT_EQ(fur::parseFurScale("real")->mode, fur::FurScale::Mode::RealSize);
    EXPECT_DOUBLE_EQ(fur::parseFurScale("0.25")->value, 0.25);
    for (const char* bad : {"", "0", "-1", "inf", "nan", "2x", "big"})
        EXPECT_FALSE(fur::parseFurScale(bad)) << bad;
    EXPECT_EQ(fur::toString(*fur::parseFurScale("0.25")), "0.25");
}
