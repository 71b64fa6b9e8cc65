// UV islands (fur/mesh/uv_islands.hpp) on meshes whose layouts are worked
// by hand, and the CPU reference's own flood fill
// (core/src/reference/reference_islands.hpp) giving the same sizes.

#include "reference/reference_islands.hpp"

#include <furtest/test_meshes.hpp>

#include <fur/mesh/shapes.hpp>
#include <fur/mesh/uv_islands.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

// One unit quad in z = 0 at x in [x0, x0 + 1], its UVs `uv0` + (x - x0, y) x `uvSize`.
void addQuad(fur::Mesh& m, float x0, glm::vec2 uv0, float uvSize)
{
    const auto base = std::uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {{x0, 0, 0}, {x0 + 1, 0, 0}, {x0 + 1, 1, 0}, {x0, 1, 0}});
    m.uvs.insert(m.uvs.end(),
                 {uv0, uv0 + glm::vec2(uvSize, 0), uv0 + glm::vec2(uvSize), uv0 + glm::vec2(0, uvSize)});
    m.normals.insert(m.normals.end(), 4, {0, 0, 1});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void expectReferenceAgrees(const fur::Mesh& mesh)
{
    const std::vector<float> renderer = fur::findUvIslands(mesh).vertexUnitsPerUv();
    const std::vector<double> reference = fur::reference::islandUnitsPerUv(mesh);
    ASSERT_EQ(renderer.size(), reference.size());
    for (std::size_t v = 0; v < renderer.size(); ++v)
        EXPECT_NEAR(renderer[v], reference[v], 1e-5 * std::max(1.0, reference[v])) << "vertex " << v;
}

} // namespace

TEST(UvIslands, TwoHalvesOfDifferentTexelDensitiesAreTwoIslandsSizedByTheirOwnAreas)
{
    // The left half: 25 x 50 units over 0.5 x 1 of UV, 50 units per UV
    // unit; the right: the same surface over 4 times the UV on each axis, 12.5.
    const fur::Mesh mesh = furtest::twoDensityIslands(4.0);
    const fur::UvIslands found = fur::findUvIslands(mesh);
    ASSERT_EQ(found.islands.size(), 2u);
    EXPECT_EQ(found.islands[0].triangles, 128u);
    EXPECT_NEAR(found.islands[0].surfaceArea, 1250.0, 1e-9);
    EXPECT_NEAR(found.islands[0].uvArea, 0.5, 1e-12);
    EXPECT_NEAR(found.islands[0].unitsPerUv(), 50.0, 1e-9);
    EXPECT_NEAR(found.islands[1].uvArea, 8.0, 1e-9);
    EXPECT_NEAR(found.islands[1].unitsPerUv(), 12.5, 1e-9);
    const std::vector<float> perVertex = found.vertexUnitsPerUv();
    EXPECT_FLOAT_EQ(perVertex.front(), 50.0f);
    EXPECT_FLOAT_EQ(perVertex.back(), 12.5f);
    expectReferenceAgrees(mesh);
}

TEST(UvIslands, ASeamSplitsAndAnEdgeWithTheSameUvsOnBothSidesJoins)
{
    // Two quads meeting at x = 1, each vertex its own (as an exporter splits
    // hard normals): with the same UVs along the edge they are one island,
    // with the right one's UVs moved they are two.
    fur::Mesh joined;
    addQuad(joined, 0.0f, {0.0f, 0.0f}, 0.25f);
    addQuad(joined, 1.0f, {0.25f, 0.0f}, 0.25f);
    const fur::UvIslands one = fur::findUvIslands(joined);
    ASSERT_EQ(one.islands.size(), 1u);
    EXPECT_NEAR(one.islands[0].surfaceArea, 2.0, 1e-12);
    EXPECT_NEAR(one.islands[0].unitsPerUv(), 4.0, 1e-6); // 2 units over 2 x 0.0625 of UV
    expectReferenceAgrees(joined);

    fur::Mesh seamed;
    addQuad(seamed, 0.0f, {0.0f, 0.0f}, 0.25f);
    addQuad(seamed, 1.0f, {0.5f, 0.5f}, 0.5f);
    const fur::UvIslands two = fur::findUvIslands(seamed);
    ASSERT_EQ(two.islands.size(), 2u);
    EXPECT_NEAR(two.islands[0].unitsPerUv(), 4.0, 1e-6);
    EXPECT_NEAR(two.islands[1].unitsPerUv(), 2.0, 1e-6);
    expectReferenceAgrees(seamed);
}

TEST(UvIslands, PartsNeverShareAnIslandAcrossAnEdge)
{
    fur::Mesh mesh;
    addQuad(mesh, 0.0f, {0.0f, 0.0f}, 0.25f);
    addQuad(mesh, 1.0f, {0.25f, 0.0f}, 0.25f);
    mesh.parts = {{.firstIndex = 0, .indexCount = 6, .node = "Left", .mesh = "L"},
                  {.firstIndex = 6, .indexCount = 6, .node = "Right", .mesh = "R"}};
    const fur::UvIslands found = fur::findUvIslands(mesh);
    ASSERT_EQ(found.islands.size(), 2u);
    EXPECT_EQ(found.islands[0].part, 0u);
    EXPECT_EQ(found.islands[1].part, 1u);
    expectReferenceAgrees(mesh);
}

TEST(UvIslands, TrianglesSharingOnlyAVertexAreOneIslandSoEveryVertexHasOne)
{
    // A bowtie: two triangles meeting at vertex 0 alone, and a vertex no
    // triangle uses.
    fur::Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}, {5, 5, 5}};
    mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {-1, 0}, {-1, -1}, {0, 0}};
    mesh.normals.assign(6, {0, 0, 1});
    mesh.indices = {0, 1, 2, 0, 3, 4};
    const fur::UvIslands found = fur::findUvIslands(mesh);
    ASSERT_EQ(found.islands.size(), 1u);
    EXPECT_EQ(found.vertexIsland[0], 0u);
    EXPECT_EQ(found.vertexIsland[5], fur::UvIslands::kNoIsland);
    EXPECT_FLOAT_EQ(found.vertexUnitsPerUv()[5], 0.0f);
    EXPECT_NEAR(found.islands[0].unitsPerUv(), 1.0, 1e-12);
    expectReferenceAgrees(mesh);
}

TEST(UvIslands, AnIslandWithoutUvAreaHasNoSize)
{
    fur::Mesh mesh;
    addQuad(mesh, 0.0f, {0.3f, 0.7f}, 0.0f); // every corner at one UV, as a mesh without UVs
    const fur::UvIslands found = fur::findUvIslands(mesh);
    ASSERT_EQ(found.islands.size(), 1u);
    EXPECT_EQ(found.islands[0].uvArea, 0.0);
    EXPECT_EQ(found.islands[0].unitsPerUv(), 0.0);
    expectReferenceAgrees(mesh);
}

TEST(UvIslands, ThePlaneIsOneIslandOfFiftyUnitsPerUvAndTheBoxSixFaces)
{
    // makePlane: 50 x 50 units over the unit square of UV.
    const fur::UvIslands plane = fur::findUvIslands(fur::makePlane());
    ASSERT_EQ(plane.islands.size(), 1u);
    EXPECT_NEAR(plane.islands[0].unitsPerUv(), 50.0, 1e-6);
    // The rounded box: one island per face (each spans the unit square),
    // the six alike by symmetry.
    const fur::UvIslands box = fur::findUvIslands(fur::makeRoundedBox());
    ASSERT_EQ(box.islands.size(), 6u);
    for (const fur::UvIsland& face : box.islands)
        EXPECT_NEAR(face.unitsPerUv(), box.islands[0].unitsPerUv(), 1e-6);
    expectReferenceAgrees(fur::makeRoundedBox());
    expectReferenceAgrees(fur::makeUvSphere());
}
