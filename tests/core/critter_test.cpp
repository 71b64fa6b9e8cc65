// The project's own character (fur/mesh/critter.hpp): a valid skinned
// mesh on an unskinned base, UV islands of several texel densities, a walk
// that moves the legs and loops, and the defaults a character gets.

#include <fur/mesh/critter.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/pose.hpp>
#include <fur/mesh/uv_islands.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/sources/sources.hpp>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>

TEST(Critter, IsASkinnedBodyOnAnUnskinnedBaseWhichIsBareByDefault)
{
    const fur::ImportedMesh critter = fur::loadMeshByNameOrFile("critter");
    ASSERT_NO_THROW(fur::validateMesh(critter.mesh, "critter"));
    ASSERT_EQ(critter.mesh.parts.size(), 2u);
    EXPECT_TRUE(fur::partSkinned(critter.mesh, 0));
    EXPECT_FALSE(fur::partSkinned(critter.mesh, 1));
    EXPECT_EQ(fur::defaultBareParts(critter.mesh), (std::vector<std::uint32_t>{1}));
    // The fitted scale goes by the body, not the 80 cm base.
    const fur::Bounds body = fur::furredBounds(critter.mesh, {1});
    EXPECT_LT(body.size().y, critter.mesh.bounds().size().y);
    EXPECT_GT(body.min.z, -0.5) << "the base lies below the feet";
    // Built-in units: centimetres, fur at its real size.
    EXPECT_EQ(fur::defaultFurScale(critter.mesh).mode, fur::FurScale::Mode::RealSize);
    EXPECT_NEAR(body.size().x, 88.0, 1.0) << "nose (x = 40) to tail tip (x = -48)";
}

TEST(Critter, ItsPartsAreUvIslandsOfDifferentTexelDensities)
{
    const fur::Mesh mesh = fur::loadMeshByNameOrFile("critter").mesh;
    const fur::UvIslands found = fur::findUvIslands(mesh);
    std::vector<double> body;
    for (const fur::UvIsland& island : found.islands)
        if (island.part == 0)
            body.push_back(island.unitsPerUv());
    // Body, four legs, head, tail; the body's tube one island with its
    // seam along the back (a cylinder cut open is still connected).
    EXPECT_EQ(body.size(), 7u);
    const auto [lo, hi] = std::minmax_element(body.begin(), body.end());
    EXPECT_GT(*lo, 0.0);
    EXPECT_GT(*hi / *lo, 1.5) << "islands of several texel densities";
}

TEST(Critter, ItsWalkMovesTheLegsLeavesTheBaseAndLoops)
{
    const fur::ImportedMesh critter = fur::loadMeshByNameOrFile("critter");
    const auto walk = critter.rig.findClip("Walk");
    ASSERT_TRUE(walk.has_value());
    EXPECT_DOUBLE_EQ(critter.rig.clips[std::size_t(*walk)].duration, 1.0);
    const fur::DeformationBounds bounds(critter.mesh);
    const fur::Pose a = critter.rig.pose(*walk, 0.25), b = critter.rig.pose(*walk, 0.75);
    ASSERT_EQ(a.palette.size(), critter.mesh.deformation.paletteSize);
    const fur::Bounds atA = bounds.at(a), atB = bounds.at(b);
    EXPECT_GT(glm::length(atA.min - atB.min) + glm::length(atA.max - atB.max), 1.0) << "the legs swing";
    // The first and last keys alike: the walk loops without a jump.
    const fur::Pose start = critter.rig.pose(*walk, 0.0), end = critter.rig.pose(*walk, 0.999999);
    for (std::size_t i = 0; i < start.palette.size(); ++i)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(start.palette[i][c][r], end.palette[i][c][r], 1e-3);
    // The base's vertices have no weights: no pose moves them.
    const std::uint32_t firstBaseIndex = critter.mesh.parts[1].firstIndex;
    const std::uint32_t baseVertex = critter.mesh.indices[firstBaseIndex];
    for (const float w : critter.mesh.deformation.influences[baseVertex].weights)
        EXPECT_EQ(w, 0.0f);
}
