// Closed surfaces (fur/mesh/closed_surface.hpp) by hand-built cases: what
// lets the renderer skip the shells hidden behind a mesh's near side.

#include <furtest/test_support.hpp>

#include <fur/mesh/closed_surface.hpp>
#include <fur/mesh/shapes.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using furtest::splitUnitCube;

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
    const fur::Mesh other = splitUnitCube();
    const auto offset = std::uint32_t(two.positions.size());
    for (std::size_t i = 0; i < other.positions.size(); ++i) {
        two.positions.push_back(other.positions[i] + glm::vec3(3.0f, 0.0f, 0.0f));
        two.normals.push_back(other.normals[i]);
        two.uvs.push_back(other.uvs[i]);
    }
    for (const std::uint32_t i : other.indices)
        two.indices.push_back(i + offset);
    EXPECT_TRUE(fur::closedSurface(two.positions, two.indices));
    EXPECT_NEAR(fur::enclosedVolume(two.positions, two.indices), 2.0, 1e-12);
}

TEST(ClosedSurface, InsideOutOrWithNormalsInwardItIsNotOutward)
{
    fur::Mesh inverted = splitUnitCube(); // every triangle wound the other way: closed, volume -1
    for (std::size_t t = 0; t < inverted.indices.size(); t += 3)
        std::swap(inverted.indices[t + 1], inverted.indices[t + 2]);
    EXPECT_TRUE(fur::closedSurface(inverted.positions, inverted.indices));
    EXPECT_NEAR(fur::enclosedVolume(inverted.positions, inverted.indices), -1.0, 1e-12);
    EXPECT_FALSE(fur::closedOutwardSurface(inverted));

    fur::Mesh inward = splitUnitCube(); // wound outward, one vertex's normal turned in
    inward.normals[5] = -inward.normals[5];
    EXPECT_FALSE(fur::closedOutwardSurface(inward));

    // One normal leaning 29 degrees off its face passes, 31 degrees does not:
    // a clip by vertex normals would reach faces that face the eye.
    for (const auto& [degrees, outward] : {std::pair{29.0, true}, std::pair{31.0, false}}) {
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
