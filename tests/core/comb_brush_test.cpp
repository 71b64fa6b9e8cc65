// Picking and the comb brush on the CPU (fur/mesh/mesh_picker.hpp,
// fur/groom/comb_brush.hpp): the hierarchy agrees with testing every
// triangle, and a dab writes the drag in each texel's tangent frame where
// the brush is, on both sides of a UV seam, nothing elsewhere, and undoes
// to the exact values.

#include "reference/reference_deformation.hpp"

#include <fur/base/error.hpp>
#include <fur/groom/comb_brush.hpp>
#include <fur/image/image_io.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/mesh_picker.hpp>
#include <fur/mesh/shapes.hpp>

#include <gtest/gtest.h>

#include "furtest/test_meshes.hpp"
#include "furtest/test_support.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <random>

namespace {

std::vector<glm::dvec3> positionsOf(const fur::Mesh& mesh)
{
    return {mesh.positions.begin(), mesh.positions.end()};
}

// Every triangle tested: the nearest hit, or none.
std::optional<fur::PickHit> bruteForce(const fur::Mesh& mesh, const glm::dvec3& origin, const glm::dvec3& dir)
{
    std::optional<fur::PickHit> best;
    for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t) {
        const auto hit =
            fur::MeshPicker::intersect(origin, dir, glm::dvec3(mesh.positions[mesh.indices[t * 3]]),
                                       glm::dvec3(mesh.positions[mesh.indices[t * 3 + 1]]),
                                       glm::dvec3(mesh.positions[mesh.indices[t * 3 + 2]]));
        if (hit && (!best || hit->distance < best->distance)) {
            best = hit;
            best->triangle = t;
        }
    }
    return best;
}

// A direction map of "no bend" everywhere.
fur::Image flatMap(int size)
{
    fur::Image map(size, size, 2);
    std::fill(map.pixels.begin(), map.pixels.end(), 0.5f);
    return map;
}

glm::dvec2 vectorAt(const fur::Image& map, int x, int y)
{
    return {map.at(x, y, 0) * 2.0 - 1.0, map.at(x, y, 1) * 2.0 - 1.0};
}

} // namespace

TEST(MeshPicker, AgreesWithTestingEveryTriangleOnRandomRaysThroughEdgesAndVertices)
{
    for (const fur::Mesh& mesh : {fur::makeUvSphere(25.0, 24, 12), fur::makeRoundedBox(), fur::makeTorus()}) {
        const fur::MeshPicker picker(positionsOf(mesh), mesh.indices);
        std::mt19937_64 random(7);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        int hits = 0;
        for (int r = 0; r < 3000; ++r) {
            const glm::dvec3 origin(unit(random) * 80.0, unit(random) * 80.0, unit(random) * 80.0);
            glm::dvec3 target;
            const int kind = r % 3;
            // Aimed at a vertex, at a point on an edge, or anywhere.
            const std::uint32_t t = std::uint32_t(random() % mesh.triangleCount());
            const glm::dvec3 a(mesh.positions[mesh.indices[t * 3]]),
                b(mesh.positions[mesh.indices[t * 3 + 1]]);
            if (kind == 0)
                target = a;
            else if (kind == 1)
                target = a + (b - a) * (0.5 + 0.5 * unit(random));
            else
                target = glm::dvec3(unit(random), unit(random), unit(random)) * 30.0;
            const glm::dvec3 dir = target - origin;
            const auto fast = picker.pick(origin, dir);
            const auto slow = bruteForce(mesh, origin, dir);
            ASSERT_EQ(fast.has_value(), slow.has_value()) << r;
            if (!fast)
                continue;
            ++hits;
            EXPECT_NEAR(fast->distance, slow->distance, 1e-9 * slow->distance) << r;
            EXPECT_NEAR(glm::length(fast->position - slow->position), 0.0, 1e-9 * glm::length(dir)) << r;
        }
        EXPECT_GT(hits, 1500);
    }
}

TEST(MeshPicker, FindsEveryTriangleNearAPointAndNoOther)
{
    const fur::Mesh sphere = fur::makeUvSphere(25.0, 32, 16);
    const fur::MeshPicker picker(positionsOf(sphere), sphere.indices);
    std::vector<std::uint32_t> near;
    picker.trianglesNear({25.0, 0.0, 0.0}, 6.0, near);
    std::sort(near.begin(), near.end());
    // Every triangle with a corner within the radius is found (a sufficient
    // test of the ones certainly near), and every one found is near (its
    // farthest corner within radius plus its longest edge).
    for (std::uint32_t t = 0; t < sphere.triangleCount(); ++t) {
        double nearest = 1e300, longest = 0.0;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 p(sphere.positions[sphere.indices[t * 3 + std::uint32_t(k)]]);
            const glm::dvec3 q(sphere.positions[sphere.indices[t * 3 + std::uint32_t((k + 1) % 3)]]);
            nearest = std::min(nearest, glm::length(p - glm::dvec3(25.0, 0.0, 0.0)));
            longest = std::max(longest, glm::length(p - q));
        }
        const bool found = std::binary_search(near.begin(), near.end(), t);
        if (nearest <= 6.0) {
            EXPECT_TRUE(found) << t;
        }
        if (found) {
            EXPECT_LE(nearest, 6.0 + longest) << t;
        }
    }
    EXPECT_FALSE(near.empty());
}

TEST(CombBrush, ADragAcrossAPlaneWritesItsDirectionUnderTheBrushAndNothingElse)
{
    // The plane is 50 units square in z = 0, UVs (0, 0) to (1, 1) across it,
    // u along +X: a 64 x 64 map has 1.28 texels per unit.
    const fur::Mesh plane = fur::makePlane(25.0, 8);
    const fur::BrushSurface surface(plane);
    fur::Image map = flatMap(64);
    const fur::Image before = map;
    fur::BrushSettings brush{fur::BrushMode::Comb, 6.0, 1.0, 0.0}; // hard edge, full strength
    const glm::dvec3 centre(3.0, -2.0, 0.0);
    const fur::MapPatch patch = fur::CombBrush::dab(map, surface, centre, {0, 0, 1}, {1.5, 0.0, 0.0}, brush);
    ASSERT_FALSE(patch.empty());
    int painted = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool changed = vectorAt(map, x, y) != vectorAt(before, x, y);
            if (changed) {
                ++painted;
                // +X is +T: the vector (1, 0) at full strength.
                EXPECT_NEAR(vectorAt(map, x, y).x, 1.0, 1e-6);
                EXPECT_NEAR(vectorAt(map, x, y).y, 0.0, 1e-6);
                EXPECT_GE(x, patch.x);
                EXPECT_LT(x, patch.x + patch.width);
                EXPECT_GE(y, patch.y);
                EXPECT_LT(y, patch.y + patch.height);
            }
        }
    // The brush's disc holds pi 6^2 = 113 units^2, 185 texels of 0.61 units^2.
    EXPECT_NEAR(painted, 113.1 * (64.0 / 50.0) * (64.0 / 50.0), 25.0);
    // Every painted texel's centre lies within the radius: the distance is
    // measured on the surface, with x along u and y along v or against it.
    const auto within = [&](int x, int y, bool flipV) {
        const double px = -25.0 + (x + 0.5) / 64.0 * 50.0;
        const double py = flipV ? 25.0 - (y + 0.5) / 64.0 * 50.0 : -25.0 + (y + 0.5) / 64.0 * 50.0;
        return glm::length(glm::dvec2(px, py) - glm::dvec2(centre)) <= 6.0;
    };
    bool vUp = true, vDown = true;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool changed = vectorAt(map, x, y) != vectorAt(before, x, y);
            vUp = vUp && (changed == within(x, y, false));
            vDown = vDown && (changed == within(x, y, true));
        }
    EXPECT_TRUE(vUp || vDown) << "the painted texels are exactly those within the brush";
    // Undo: the exact values back.
    fur::restore(map, patch);
    EXPECT_EQ(map.pixels, before.pixels);
    // Half strength: half way from no bend to +T.
    brush.strength = 0.5;
    fur::CombBrush::dab(map, surface, centre, {0, 0, 1}, {1.0, 0.0, 0.0}, brush);
    const int cx = int((3.0 + 25.0) / 50.0 * 64.0);
    bool found = false;
    for (int y = 0; y < 64 && !found; ++y)
        if (vectorAt(map, cx, y) != vectorAt(before, cx, y)) {
            EXPECT_NEAR(vectorAt(map, cx, y).x, 0.5, 1e-6);
            found = true;
        }
    EXPECT_TRUE(found);
}

TEST(CombBrush, AStrokeOverAUvSeamPaintsBothSidesInTheirOwnFrames)
{
    // Two unit quads meeting at x = 0 in space, in two UV islands: the left
    // one at u in [0, 0.5] running with +X, the right one at u in [0.5, 1]
    // mirrored (u falls as x grows), so the seam's two sides sit at u = 0.5
    // and u = 1 of the map.
    fur::Mesh m = furtest::mirroredUvQuads();
    fur::generateTangents(m);
    const fur::BrushSurface surface(m);
    fur::Image map = flatMap(32);
    const fur::Image before = map;
    const fur::BrushSettings brush{fur::BrushMode::Comb, 0.2, 1.0, 0.0};
    ASSERT_FALSE(fur::CombBrush::dab(map, surface, {0.0, 0.5, 0.0}, {0, 0, 1}, {1, 0, 0}, brush).empty());
    int left = 0, right = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            if (vectorAt(map, x, y) == vectorAt(before, x, y))
                continue;
            const double u = (x + 0.5) / 32.0;
            if (u > 0.4 && u < 0.5) {
                ++left;
                EXPECT_NEAR(vectorAt(map, x, y).x, 1.0, 1e-6); // +X is +u here
            } else if (u > 0.9) {
                ++right;
                EXPECT_NEAR(vectorAt(map, x, y).x, -1.0, 1e-6); // and -u on the mirrored side
            } else {
                ADD_FAILURE() << "painted far from the seam at u = " << u;
            }
        }
    EXPECT_GT(left, 0);
    EXPECT_GT(right, 0);
}

TEST(CombBrush, LengthModesOffTheMeshAndAWrongMapAreAsDocumented)
{
    const fur::Mesh plane = fur::makePlane(25.0, 4);
    const fur::BrushSurface surface(plane);
    fur::Image length(16, 16, 1);
    std::fill(length.pixels.begin(), length.pixels.end(), 0.8f);
    const glm::dvec3 centre(0.0, 0.0, 0.0), up(0, 0, 1), none(0.0);
    const auto valueAfter = [&](fur::BrushMode mode) {
        fur::Image map = length;
        fur::CombBrush::dab(map, surface, centre, up, none, {mode, 5.0, 1.0, 0.0});
        return map.at(8, 8);
    };
    EXPECT_NEAR(valueAfter(fur::BrushMode::Lengthen), 1.0, 1e-6);
    EXPECT_NEAR(valueAfter(fur::BrushMode::Shorten), 0.4, 1e-6);
    EXPECT_NEAR(valueAfter(fur::BrushMode::Cut), 0.0, 1e-6);
    EXPECT_NEAR(valueAfter(fur::BrushMode::Smooth), 0.8, 1e-6);
    // Off the mesh: nothing.
    fur::Image map = flatMap(16);
    EXPECT_TRUE(fur::CombBrush::dab(map, surface, {0.0, 0.0, 40.0}, up, {1, 0, 0}, {}).empty());
    EXPECT_EQ(map.pixels, flatMap(16).pixels);
    // The back of the surface: nothing either.
    EXPECT_TRUE(
        fur::CombBrush::dab(map, surface, centre, -up, {1, 0, 0}, {fur::BrushMode::Comb, 5.0, 1.0, 0.0})
            .empty());
    // A comb needs a two-channel map.
    EXPECT_THROW(fur::CombBrush::dab(length, surface, centre, up, {1, 0, 0}, {}), fur::Error);
    // The falloff: full weight inside (1 - falloff) of the radius, 0 at it.
    const fur::BrushSettings soft{fur::BrushMode::Comb, 4.0, 0.6, 0.5};
    EXPECT_DOUBLE_EQ(fur::brushWeight(soft, 1.0), 0.6);
    EXPECT_DOUBLE_EQ(fur::brushWeight(soft, 3.0), 0.6 * 0.5); // halfway down the smoothstep
    EXPECT_DOUBLE_EQ(fur::brushWeight(soft, 4.0), 0.0);
    EXPECT_DOUBLE_EQ(fur::brushWeight(soft, 4.5), 0.0);
}

TEST(CombBrush, PaintedMapsSaveAsSixteenBitPngsThatReadBackToTheLevel)
{
    furtest::TempDir dir;
    fur::Image map(8, 4, 2);
    for (std::size_t i = 0; i < map.pixels.size(); ++i)
        map.pixels[i] = float(i) / float(map.pixels.size()); // not k/255
    map.highDynamicRange = true;
    const std::string file = dir.file("direction.png");
    fur::writePng16(map, file);
    const fur::LoadedImage back = fur::loadImage(file);
    ASSERT_EQ(back.image.channels, 3); // red, green and blue 0
    EXPECT_TRUE(back.image.highDynamicRange);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            for (int c = 0; c < 2; ++c)
                EXPECT_NEAR(back.image.at(x, y, c), map.at(x, y, c), 0.5 / 65535.0 + 1e-7);
            EXPECT_EQ(back.image.at(x, y, 2), 0.0f);
        }
    // Nothing of a failed write is left: the folder has only the file.
    EXPECT_THROW(fur::writePng16(map, dir.file("missing/direction.png")), fur::Error);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(CombBrush, AnAnimatedMeshIsPickedAndPaintedInThePoseItShows)
{
    furtest::TempDir dir;
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(dir.file("tube.gltf")));
    const fur::Pose pose = im.rig.pose(0, 0.75);
    // The brush's posing agrees with the reference's own (two codes, one glTF rule).
    const fur::PosedSurface posed = fur::poseSurface(im.mesh, pose);
    const fur::reference::PosedVertices oracle = fur::reference::poseVertices(im.mesh, pose);
    for (std::size_t v = 0; v < posed.positions.size(); ++v) {
        EXPECT_NEAR(glm::length(posed.positions[v] - oracle.positions[v]), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(posed.normals[v] - oracle.normals[v]), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(glm::dvec3(posed.tangents[v]), posed.normals[v]), 0.0, 1e-6);
    }
    // A ray at the bent tube's top hits it there; at the rest pose's top it
    // would find nothing (the tube has bent away).
    const fur::BrushSurface surface(im.mesh, pose);
    const fur::BrushSurface rest(im.mesh);
    glm::dvec3 top(0.0);
    for (const glm::dvec3& p : posed.positions)
        if (p.y > top.y)
            top = p;
    const glm::dvec3 origin = top + glm::dvec3(0.0, 0.0, 5.0);
    const auto hit = surface.picker().pick(origin, top - origin);
    ASSERT_TRUE(hit);
    EXPECT_LT(glm::length(hit->position - top), 0.3);
    EXPECT_FALSE(rest.picker().pick(origin, top - origin));
}
