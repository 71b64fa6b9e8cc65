// Fins by hand-worked cases (docs/strand-shape.md, "Fins"): the edges they
// stand on (fur/mesh/mesh_edges.hpp, and the reference's own EdgeSet), what
// a fin fragment shows (the reference's side view), and the preset's fins
// block.

#include "reference/reference_fins.hpp"
#include "reference/reference_sampling.hpp"

#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/mesh/mesh_edges.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <glm/common.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

using testing::HasSubstr;

namespace {

// The mesh's distinct places (positions within 1e-5 of its largest side
// are one, found by brute force) and its triangles with three of them.
std::pair<std::size_t, std::size_t> weldedCounts(const fur::Mesh& m)
{
    const glm::dvec3 size = m.bounds().size();
    const double eps = 1e-5 * std::max({size.x, size.y, size.z});
    std::vector<std::size_t> place(m.positions.size());
    std::vector<std::size_t> representatives;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        place[v] = representatives.size();
        for (std::size_t r = 0; r < representatives.size(); ++r) {
            const glm::dvec3 d =
                glm::abs(glm::dvec3(m.positions[representatives[r]]) - glm::dvec3(m.positions[v]));
            if (d.x <= eps && d.y <= eps && d.z <= eps) {
                place[v] = r;
                break;
            }
        }
        if (place[v] == representatives.size())
            representatives.push_back(v);
    }
    std::size_t faces = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const std::size_t a = place[m.indices[t]], b = place[m.indices[t + 1]], c = place[m.indices[t + 2]];
        if (a != b && b != c && c != a)
            ++faces;
    }
    return {representatives.size(), faces};
}

} // namespace

TEST(Fins, AQuadHasFiveEdgesInItsFirstTrianglesWinding)
{
    const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<std::uint32_t> indices = {0, 1, 2, 0, 2, 3};
    const std::vector<fur::MeshEdge> edges = fur::meshEdges(positions, indices);
    ASSERT_EQ(edges.size(), 5u);
    const std::array<std::array<std::uint32_t, 3>, 5> expected = {
        {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}, {2, 3, 1}, {3, 0, 1}}};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(edges[i].a, expected[i][0]) << i;
        EXPECT_EQ(edges[i].b, expected[i][1]) << i;
        EXPECT_EQ(edges[i].triangle, expected[i][2]) << i;
    }
    // The reference's own set finds the same edges in the same order.
    std::vector<std::array<std::uint32_t, 2>> reference;
    fur::reference::EdgeSet set(positions);
    set.add(indices, reference);
    ASSERT_EQ(reference.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_EQ(reference[i], (std::array<std::uint32_t, 2>{expected[i][0], expected[i][1]})) << i;
    // Given again, it has them all already: each edge once across runs.
    set.add(indices, reference);
    EXPECT_EQ(reference.size(), 5u);
}

TEST(Fins, ACubeSplitAtItsCornersHasTwelveEdgesAndSixDiagonals)
{
    const fur::Mesh cube = furtest::splitUnitCube();
    const std::vector<fur::MeshEdge> edges = fur::meshEdges(cube.positions, cube.indices);
    EXPECT_EQ(edges.size(), 18u); // not 36: the split vertices share their edges
    std::vector<std::array<std::uint32_t, 2>> reference;
    fur::reference::EdgeSet(cube.positions).add(cube.indices, reference);
    ASSERT_EQ(reference.size(), edges.size());
    for (std::size_t i = 0; i < edges.size(); ++i)
        EXPECT_EQ(reference[i], (std::array<std::uint32_t, 2>{edges[i].a, edges[i].b})) << i;
}

TEST(Fins, ClosedMeshesKeepEulersFormula)
{
    // V - E + F = 2 for a closed surface of genus 0, counted on distinct
    // positions (seams and poles welded) and non-degenerate triangles; the
    // torus (genus 1) has V - E + F = 0.
    for (const auto& [name, mesh, euler] :
         {std::tuple{"sphere", fur::makeUvSphere(), 2}, std::tuple{"box", fur::makeRoundedBox(), 2},
          std::tuple{"torus", fur::makeTorus(), 0}}) {
        const auto [vertices, faces] = weldedCounts(mesh);
        const std::size_t edges = fur::meshEdges(mesh.positions, mesh.indices).size();
        EXPECT_EQ(long(vertices) - long(edges) + long(faces), euler) << name;
    }
}

TEST(Fins, TheSideViewIsTheLightThroughEightTexelsAcrossTheEdge)
{
    // A mask of 16 x 16 whose columns x = 4 and 5 hold 0.5, the rest 0; an
    // edge along v (the UV changes along y on screen): across it is u, so
    // the eight reads from 3.5 texels left of the fragment to 3.5 right
    // cross both columns: 1 - (1 - 0.5)^2 = 0.75.
    fur::Image mask(16, 16, 1);
    for (int y = 0; y < 16; ++y)
        mask.at(4, y, 0) = mask.at(5, y, 0) = 0.5f;
    mask.highDynamicRange = true;
    const fur::reference::Texture texture(mask);
    const glm::dvec2 dx(0.0), dy(0.0, 1.0 / 16.0); // along the edge: v
    const glm::dvec2 at(8.0 / 16.0, 0.5);          // reads at the texel centres 11.5 down to 4.5
    EXPECT_NEAR(fur::reference::finSideView(nullptr, texture, at, dx, dy, 0.0), 0.75, 1e-12);
    // Far from the columns there is nothing to see.
    EXPECT_NEAR(fur::reference::finSideView(nullptr, texture, glm::dvec2(12.5 / 16.0, 0.5), dx, dy, 0.0), 0.0,
                1e-12);
    // An edge along u looks across v: every read in one column.
    const glm::dvec2 alongU(1.0 / 16.0, 0.0);
    EXPECT_NEAR(fur::reference::finSideView(nullptr, texture, glm::dvec2(4.5 / 16.0, 0.5), alongU, dx, 0.0),
                1.0 - std::pow(0.5, 8), 1e-12);
    // Shaped: above a strand's end nothing shows (length variation 1 with
    // G = 1 everywhere ends every strand at the root).
    fur::Image shapedMask(16, 16, 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            shapedMask.at(x, y, 0) = (x == 4 || x == 5) ? 0.5f : 0.0f;
            shapedMask.at(x, y, 1) = 0.5f;
        }
    shapedMask.highDynamicRange = true;
    fur::StrandSettings shape;
    shape.lengthVariation = 1.0; // strands end at 1 - 0.5 = 0.5
    const fur::reference::Texture shapedTexture(shapedMask);
    EXPECT_NEAR(fur::reference::finSideView(&shape, shapedTexture, at, dx, dy, 0.25), 0.75, 1e-12);
    EXPECT_EQ(fur::reference::finSideView(&shape, shapedTexture, at, dx, dy, 0.6), 0.0);
}

TEST(Fins, ThePresetsFinsBlockRoundTripsAndIsWrittenOnlyWhenSet)
{
    fur::Preset p = fur::defaultPreset();
    EXPECT_FALSE(p.fins.on());
    EXPECT_THAT(fur::presetToJson(p), testing::Not(HasSubstr("\"fins\"")));
    p.fins = {0.7, 6.0};
    EXPECT_EQ(fur::parsePreset(fur::presetToJson(p), "fins.json"), p);
    nlohmann::json doc = nlohmann::json::parse(fur::presetToJson(fur::defaultPreset()));
    doc["fins"] = {{"strength", 0.4}};
    const fur::Preset partial = fur::parsePreset(doc.dump(), "partial.json");
    EXPECT_EQ(partial.fins.strength, 0.4);
    EXPECT_EQ(partial.fins.fade, fur::FinSettings{}.fade);
    for (const auto& [block, path] :
         {std::pair{nlohmann::json{{"strength", 1.5}}, "/fins/strength"},
          std::pair{nlohmann::json{{"strength", 0.5}, {"fade", 0.0}}, "/fins/fade"},
          std::pair{nlohmann::json{{"fade", 4.0}}, "strength"},
          std::pair{nlohmann::json{{"strength", 0.5}, {"width", 2.0}}, "width"}}) {
        doc["fins"] = block;
        try {
            fur::parsePreset(doc.dump(), "bad.json");
            FAIL() << block.dump() << " accepted";
        } catch (const fur::Error& e) {
            EXPECT_THAT(e.what(), testing::AllOf(HasSubstr("bad.json"), HasSubstr(path))) << block.dump();
        }
    }
}

TEST(Fins, TheDemoPresetsHaveNoneAndShaggyFurHasThem)
{
    for (const char* id : {"leopard", "cow", "chick", "timber-wolf", "moss"})
        EXPECT_FALSE(fur::findBuiltinPreset(id)->fins.on()) << id;
    EXPECT_TRUE(fur::findBuiltinPreset("shaggy-fur")->fins.on());
}
