// Fur on or off per node, mesh or material (fur/mesh/fur_parts.hpp), on an
// imported scene written by the test: parts and materials as the file says.

#include <fur/base/error.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/shapes.hpp>

#include "furtest/test_meshes.hpp"
#include "furtest/test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using testing::AllOf;
using testing::HasSubstr;

TEST(FurParts, ImportKeepsEachPrimitiveAsANamedPartWithItsMaterial)
{
    furtest::TempDir dir;
    const fur::ImportedMesh im = fur::importGltf(furtest::writeTowerOnGround(dir.file("scene.gltf")));
    const fur::Mesh& m = im.mesh;
    ASSERT_EQ(m.parts.size(), 2u);
    EXPECT_EQ(m.parts[0].node, "Tower");
    EXPECT_EQ(m.parts[0].mesh, "TowerMesh");
    EXPECT_EQ(m.parts[1].node, "Ground");
    EXPECT_EQ(m.parts[0].indexCount, 36u); // six faces, two triangles each
    EXPECT_EQ(m.parts[1].firstIndex, 36u);
    EXPECT_EQ(m.parts[1].indexCount, 6u);
    ASSERT_EQ(m.materials.size(), 2u);
    EXPECT_EQ(m.materials[std::size_t(m.parts[0].material)].name, "Coat");
    EXPECT_EQ(m.materials[std::size_t(m.parts[0].material)].baseColour, glm::dvec4(1.0));
    EXPECT_EQ(m.materials[std::size_t(m.parts[1].material)].baseColour, glm::dvec4(0.2, 0.5, 0.3, 1.0));
    EXPECT_EQ(fur::partNames(m),
              (std::vector<std::string>{"Tower", "TowerMesh", "Coat", "Ground", "Disc", "Floor"}));
}

TEST(FurParts, NamesMatchNodesMeshesAndMaterials)
{
    furtest::TempDir dir;
    const fur::Mesh m = fur::importGltf(furtest::writeTowerOnGround(dir.file("scene.gltf"))).mesh;
    using Parts = std::vector<std::uint32_t>;
    EXPECT_EQ(fur::bareParts(m, {}, {}), Parts{});
    for (const char* name : {"Ground", "Disc", "Floor"})
        EXPECT_EQ(fur::bareParts(m, {}, {name}), Parts{1}) << name;
    // Fur on a list: everything else is bare.
    EXPECT_EQ(fur::bareParts(m, {"Coat"}, {}), Parts{1});
    EXPECT_EQ(fur::bareParts(m, {"Tower", "Ground"}, {}), (Parts{}));
    // Off wins over on.
    EXPECT_EQ(fur::bareParts(m, {"Tower"}, {"TowerMesh"}), (Parts{0, 1}));
}

TEST(FurParts, AnUnknownNameIsAnErrorListingTheNames)
{
    furtest::TempDir dir;
    const fur::Mesh m = fur::importGltf(furtest::writeTowerOnGround(dir.file("scene.gltf"))).mesh;
    try {
        fur::bareParts(m, {}, {"Grass"});
        FAIL() << "no error";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), AllOf(HasSubstr("--fur-off"), HasSubstr("Grass"), HasSubstr("'Floor'")));
    }
    EXPECT_THROW(fur::bareParts(fur::makeRoundedBox(), {"Box"}, {}), fur::Error);
}
