// Closed surfaces (fur/mesh/closed_surface.hpp) by hand-built cases: what
// lets the renderer skip the shells hidden behind a mesh's near side.

#include <furtest/test_support.hpp>

#include <fur/mesh/closed_surface.hpp>
#include <fur/mesh/shapes.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

using furtest::splitUnitCube;

namespace {

// A cube of side 2 about the origin as eight shared corners, each with the
// normal from the centre through it (smooth shading), twelve triangles
// wound outward.
fur::Mesh smoothCube()
{
    fur::Mesh m;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 p(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
        m.positions.push_back(p);
        m.normals.push_back(glm::normalize(p));
        m.uvs.emplace_back(0.0f);
    }
    // Each face's corners counter-clockwise seen from outside.
    const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
    for (const auto& f : faces)
        m.indices.insert(m.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    return m;
}

// `piece` appended to `m`, its positions moved by `offset`.
void append(fur::Mesh& m, const fur::Mesh& piece, const glm::vec3& offset)
{
    const auto first = std::uint32_t(m.positions.size());
    for (std::size_t i = 0; i < piece.positions.size(); ++i) {
        m.positions.push_back(piece.positions[i] + offset);
        m.normals.push_back(piece.normals[i]);
        m.uvs.push_back(piece.uvs[i]);
    }
    for (const std::uint32_t i : piece.indices)
        m.indices.push_back(i + first);
}

// Every triangle wound the other way and every normal turned in.
fur::Mesh insideOut(fur::Mesh m)
{
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
        std::swap(m.indices[t + 1], m.indices[t + 2]);
    for (glm::vec3& n : m.normals)
        n = -n;
    return m;
}

// The outward cube of side 3 on [0, 3]^3, and beside it a unit cube moved
// by `offset`, wound and with its normals inward when `unitInsideOut`.
fur::Mesh bigAndUnitCube(const glm::vec3& offset, bool unitInsideOut)
{
    fur::Mesh m;
    append(m, splitUnitCube(), {});
    for (glm::vec3& p : m.positions)
        p *= 3.0f;
    append(m, unitInsideOut ? insideOut(splitUnitCube()) : splitUnitCube(), offset);
    return m;
}

} // namespace

TEST(ClosedSurface, ACubeSplitAtItsCornersIsClosedAndEnclosesItsVolume)
{
    const fur::Mesh cube = splitUnitCube();
    EXPECT_TRUE(fur::closedSurface(cube.positions, cube.indices));
    EXPECT_NEAR(fur::enclosedVolume(cube.positions, cube.indices), 1.0, 1e-12);
    EXPECT_TRUE(fur::closedOutwardSurface(cube));
}

TEST(ClosedSurface, AHoleAFlippedFaceOrAThirdTriangleOnAnEdgeOpensIt)
{
    fur::Mesh holed = splitUnitCube();
    holed.indices.resize(holed.indices.size() - 3); // the last triangle gone
    EXPECT_FALSE(fur::closedSurface(holed.positions, holed.indices));

    fur::Mesh flipped = splitUnitCube();
    std::swap(flipped.indices[1], flipped.indices[2]); // the first triangle wound the other way
    EXPECT_FALSE(fur::closedSurface(flipped.positions, flipped.indices));

    fur::Mesh finned = splitUnitCube(); // the first triangle twice: its edges have three
    finned.indices.insert(finned.indices.end(), {finned.indices[0], finned.indices[1], finned.indices[2]});
    EXPECT_FALSE(fur::closedSurface(finned.positions, finned.indices));

    EXPECT_FALSE(fur::closedSurface({}, {}));
    EXPECT_FALSE(fur::closedSurface(fur::makePlane().positions, fur::makePlane().indices));
}

TEST(ClosedSurface, TrianglesWithoutAreaAndSecondComponentsKeepItClosed)
{
    fur::Mesh cube = splitUnitCube();
    cube.indices.insert(cube.indices.end(), {0, 0, 1}); // two corners alike: no area, no edge
    EXPECT_TRUE(fur::closedSurface(cube.positions, cube.indices));
    EXPECT_TRUE(fur::closedOutwardSurface(cube));

    // Two cubes apart: each closed, so together.
    fur::Mesh two = splitUnitCube();
    append(two, splitUnitCube(), {3.0f, 0.0f, 0.0f});
    EXPECT_TRUE(fur::closedSurface(two.positions, two.indices));
    EXPECT_NEAR(fur::enclosedVolume(two.positions, two.indices), 2.0, 1e-12);
    EXPECT_TRUE(fur::closedOutwardSurface(two));
}

TEST(ClosedSurface, InsideOutOrWithNormalsInwardItIsNotOutward)
{
    // Wound the other way with its normals turned in too: closed, its normals
    // on its faces' sides, but volume -1.
    const fur::Mesh inverted = insideOut(splitUnitCube());
    EXPECT_TRUE(fur::closedSurface(inverted.positions, inverted.indices));
    EXPECT_EQ(fur::largestNormalDeviation(inverted), 0.0);
    EXPECT_NEAR(fur::enclosedVolume(inverted.positions, inverted.indices), -1.0, 1e-12);
    EXPECT_FALSE(fur::closedOutwardSurface(inverted));

    fur::Mesh inward = splitUnitCube(); // wound outward, one vertex's normal turned in
    inward.normals[5] = -inward.normals[5];
    EXPECT_FALSE(fur::closedOutwardSurface(inward));

    // One normal leaning 89 degrees off its face still points out of it and
    // passes (the clip's facing allows for the lean per vertex); 91 degrees
    // points in and does not.
    for (const auto& [degrees, outward] : {std::pair{89.0, true}, std::pair{91.0, false}}) {
        fur::Mesh leaning = splitUnitCube();
        const double a = degrees * std::acos(-1.0) / 180.0;
        const glm::vec3 n = leaning.normals[0];
        const glm::vec3 side = glm::normalize(leaning.positions[1] - leaning.positions[0]);
        leaning.normals[0] = glm::normalize(float(std::cos(a)) * n + float(std::sin(a)) * side);
        EXPECT_EQ(fur::closedOutwardSurface(leaning), outward) << degrees;
    }
}

TEST(ClosedSurface, TheBuiltInSolidsAreClosedAndOutwardThePlaneIsNot)
{
    // Their seams and poles split vertices; welded, they close. The volumes
    // against the solids' own formulas: the polygons lie inside the smooth
    // solid, so a little less.
    const double pi = std::acos(-1.0);
    const fur::Mesh sphere = fur::makeUvSphere(25.0);
    const fur::Mesh torus = fur::makeTorus(20.0, 8.0);
    const fur::Mesh box = fur::makeRoundedBox(25.0, 5.0);
    for (const fur::Mesh* m : {&sphere, &torus, &box})
        EXPECT_TRUE(fur::closedOutwardSurface(*m));
    const double sphereVolume = 4.0 / 3.0 * pi * 25.0 * 25.0 * 25.0;
    EXPECT_LT(fur::enclosedVolume(sphere.positions, sphere.indices), sphereVolume);
    EXPECT_GT(fur::enclosedVolume(sphere.positions, sphere.indices), 0.98 * sphereVolume);
    const double torusVolume = 2.0 * pi * pi * 20.0 * 8.0 * 8.0;
    EXPECT_LT(fur::enclosedVolume(torus.positions, torus.indices), torusVolume);
    EXPECT_GT(fur::enclosedVolume(torus.positions, torus.indices), 0.98 * torusVolume);
    // The rounded box: the cube less its edges' and corners' rounding.
    const double r = 5.0, s = 50.0 - 2.0 * r;
    const double boxVolume = s * s * s + 6.0 * s * s * r + 3.0 * pi * r * r * s + 4.0 / 3.0 * pi * r * r * r;
    EXPECT_LT(fur::enclosedVolume(box.positions, box.indices), boxVolume);
    EXPECT_GT(fur::enclosedVolume(box.positions, box.indices), 0.99 * boxVolume);
    EXPECT_FALSE(fur::closedOutwardSurface(fur::makePlane()));
}

TEST(ClosedSurface, AnInsideOutPieceIsNotOutwardThoughTheWholeVolumeIs)
{
    // An outward cube of side 3 (volume 27) and apart from it an inside-out
    // unit cube, wound and with normals inward (volume -1): the sum is 26,
    // the second piece faces in.
    const fur::Mesh both = bigAndUnitCube({10.0f, 0.0f, 0.0f}, true);
    EXPECT_TRUE(fur::closedSurface(both.positions, both.indices));
    EXPECT_NEAR(fur::enclosedVolume(both.positions, both.indices), 26.0, 1e-9);
    EXPECT_EQ(fur::largestNormalDeviation(both), 0.0) << "each face's normals on the face's side";
    EXPECT_TRUE(fur::closedOutwardSurface(bigAndUnitCube({10.0f, 0.0f, 0.0f}, false)));
    EXPECT_FALSE(fur::closedOutwardSurface(both));
}

TEST(ClosedSurface, PiecesTouchingAtOneCornerAreTwoPieces)
{
    // The inside-out unit cube on [3, 4]^3: one corner welded to the big
    // cube's, no edge shared. Joined by that corner they would be one piece
    // of volume 26 and pass; both outward, they pass.
    const fur::Mesh both = bigAndUnitCube({3.0f, 3.0f, 3.0f}, true);
    EXPECT_TRUE(fur::closedSurface(both.positions, both.indices));
    EXPECT_NEAR(fur::enclosedVolume(both.positions, both.indices), 26.0, 1e-9);
    EXPECT_FALSE(fur::closedOutwardSurface(both));
    EXPECT_TRUE(fur::closedOutwardSurface(bigAndUnitCube({3.0f, 3.0f, 3.0f}, false)));
}

TEST(ClosedSurface, TheCreaseAngleIsTheLargestTurnAcrossAnEdge)
{
    const double pi = std::acos(-1.0);
    // A cube's edges turn 90 degrees whether its corners are split or
    // shared (the crease is the faces', not the normals').
    EXPECT_NEAR(fur::largestCreaseAngle(splitUnitCube()), pi / 2.0, 1e-12);
    EXPECT_NEAR(fur::largestCreaseAngle(smoothCube()), pi / 2.0, 1e-12);
    EXPECT_EQ(fur::largestCreaseAngle(fur::makePlane()), 0.0);
    // Two triangles on the edge (0, 0, 0)-(1, 0, 0), one in the plane z = 0,
    // the other folded up by 20 degrees about that edge.
    fur::Mesh hinge;
    const double a = 20.0 * pi / 180.0;
    hinge.positions = {{0, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0.5f, float(std::cos(a)), float(std::sin(a))}};
    hinge.normals.assign(4, glm::vec3(0, 0, 1));
    hinge.uvs.assign(4, glm::vec2(0));
    hinge.indices = {0, 2, 1, 0, 1, 3};
    EXPECT_NEAR(fur::largestCreaseAngle(hinge), a, 1e-6);
    // The built-in solids' sharpest creases: the rounded box's in its
    // rounded band (grid lines at 0, 26.6 and 45 degrees of the round, split
    // into triangles), 26.77 degrees as worked by an independent script of
    // the same grid; all below the hidden-shell clip's 30.
    const double box = fur::largestCreaseAngle(fur::makeRoundedBox());
    EXPECT_NEAR(box * 180.0 / pi, 26.77, 0.05);
    EXPECT_LT(fur::largestCreaseAngle(fur::makeUvSphere()), pi / 6.0);
    EXPECT_LT(fur::largestCreaseAngle(fur::makeTorus()), pi / 6.0);
}

TEST(ClosedSurface, TheTightestBendIsAboutTheSmallestRadius)
{
    const double pi = std::acos(-1.0);
    // One triangle whose normals turn 20 degrees from corner 1 to the other
    // two: along 0 to 1 (length 2) and 1 to 2 (length sqrt 5), 2 / a and
    // sqrt(5) / a; 0 to 2 does not turn.
    fur::Mesh fan;
    const double a = 20.0 * pi / 180.0;
    fan.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
    fan.normals = {{0, 0, 1}, {0, float(std::sin(a)), float(std::cos(a))}, {0, 0, 1}};
    fan.uvs.assign(3, glm::vec2(0));
    fan.indices = {0, 1, 2};
    EXPECT_NEAR(fur::surfaceShape(fan).smallestBendRadius, 2.0 / a, 1e-6);
    // Nothing turns on a plane.
    EXPECT_EQ(fur::surfaceShape(fur::makePlane()).smallestBendRadius,
              std::numeric_limits<double>::infinity());
    // Flat-shaded, the turn is across the hard edges: the unit cube split at
    // its corners, each triangle 1 high above a cube edge, 90 degrees: 2 / pi.
    EXPECT_NEAR(fur::surfaceShape(splitUnitCube()).smallestBendRadius, 2.0 / pi, 1e-6);
    // The smooth cube (2 wide, normals through its corners): along an edge
    // acos(1/3) = 70.5 degrees over 2, across a face's diagonal acos(-1/3)
    // = 109.5 degrees over 2 sqrt(2), the tighter: 1.48.
    EXPECT_NEAR(fur::surfaceShape(smoothCube()).smallestBendRadius,
                2.0 * std::sqrt(2.0) / std::acos(-1.0 / 3.0), 1e-6);
    // Tessellated rounds, their normals the round's: a chord over its angle,
    // a little under the radius.
    const double sphere = fur::surfaceShape(fur::makeUvSphere(25.0)).smallestBendRadius;
    const double torus = fur::surfaceShape(fur::makeTorus(20.0, 8.0)).smallestBendRadius;
    const double thin = fur::surfaceShape(fur::makeTorus(20.0, 1.5, 96, 24)).smallestBendRadius;
    const double box = fur::surfaceShape(fur::makeRoundedBox(25.0, 5.0)).smallestBendRadius;
    std::cout << "[ bends    ] sphere 25: " << sphere << ", torus 20/8: " << torus
              << ", torus 20/1.5: " << thin << ", rounded box (edges 5): " << box << "\n";
    EXPECT_NEAR(sphere, 25.0, 0.25);
    EXPECT_NEAR(torus, 8.0, 0.08);
    EXPECT_NEAR(thin, 1.5, 0.015);
    EXPECT_NEAR(box, 5.0, 0.1);
    // The thin ring flat-shaded (18 minor segments, faces 20 degrees apart,
    // each 2 x 1.5 sin 10 degrees = 0.521 wide): 0.521 / 0.349 = 1.49.
    const fur::Mesh flatRing = furtest::flatShaded(fur::makeTorus(20.0, 1.5, 96, 18));
    EXPECT_LT(fur::largestNormalDeviation(flatRing), 1e-6) << "each normal its face's";
    EXPECT_NEAR(fur::surfaceShape(flatRing).smallestBendRadius, 2.0 * 1.5 * std::sin(pi / 18.0) / (pi / 9.0),
                0.01);
    // No normals: nothing to measure, 0.
    fur::Mesh bare = fan;
    bare.normals.clear();
    EXPECT_EQ(fur::surfaceShape(bare).smallestBendRadius, 0.0);
}

TEST(ClosedSurface, TheVolumeIsExactFarFromTheOrigin)
{
    // A unit cube 10^6 units out: its corners are exact in float (steps of
    // 1/16 there), and the tetrahedra from its own corner sum to exactly 1;
    // summed from the origin, terms of 10^18 would round by about 10^2.
    fur::Mesh far;
    append(far, splitUnitCube(), {1.0e6f, -1.0e6f, 1.0e6f});
    EXPECT_EQ(fur::enclosedVolume(far.positions, far.indices), 1.0);
    EXPECT_TRUE(fur::closedOutwardSurface(far));
    EXPECT_FALSE(fur::closedOutwardSurface(insideOut(far)));
}

TEST(ClosedSurface, NormalDeviationIsTheLargestAngleToAFace)
{
    EXPECT_EQ(fur::largestNormalDeviation(splitUnitCube()), 0.0);
    // A corner's normal (1, 1, 1) / sqrt(3) against a face's (0, 0, 1).
    const fur::Mesh smooth = smoothCube();
    EXPECT_NEAR(fur::largestNormalDeviation(smooth), std::acos(1.0 / std::sqrt(3.0)), 1e-7);
    EXPECT_TRUE(fur::closedOutwardSurface(smooth)); // within 90 degrees
    fur::Mesh tilted = splitUnitCube();             // one normal past 90 degrees off its face
    tilted.normals[0] = glm::normalize(glm::vec3(0.0f, 0.3f, 1.0f));
    EXPECT_GT(fur::largestNormalDeviation(tilted), std::acos(-1.0) / 2.0);
    EXPECT_FALSE(fur::closedOutwardSurface(tilted));
    fur::Mesh none = splitUnitCube();
    none.normals.clear();
    EXPECT_EQ(fur::largestNormalDeviation(none), std::acos(-1.0));
}
