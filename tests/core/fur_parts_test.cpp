// Fur on or off per node, mesh or material (fur/mesh/fur_parts.hpp), on an
// imported scene written by the test: parts and materials as the file says.

#include <fur/base/error.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/render/fur_scale.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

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

namespace {

// A character and its prop, made by hand: part 0 "Body", a triangle within
// 1 unit of the origin skinned to joint 0 (one vertex by a weight of 0.25
// only); part 1 "Platform", a triangle 40 units wide beneath it, unskinned.
fur::Mesh characterOnPlatform(bool platformSkinned = false)
{
    fur::Mesh m;
    m.positions = {{-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-20, -5, -20}, {20, -5, -20}, {0, -5, 20}};
    m.normals.assign(6, glm::vec3(0, 0, 1));
    m.uvs.assign(6, glm::vec2(0));
    m.indices = {0, 1, 2, 3, 4, 5};
    m.parts = {{0, 3, -1, "Body", "BodyMesh"}, {3, 3, -1, "Platform", "PlatformMesh"}};
    m.deformation.paletteSize = 1;
    m.deformation.influences.resize(6);
    m.deformation.influences[2].weights[0] = 0.25f; // one weighted vertex makes a part skinned
    if (platformSkinned)
        m.deformation.influences[4].weights[0] = 1.0f;
    return m;
}

} // namespace

TEST(FurParts, ACharactersSkinnedPartsGetFurByDefaultAndItsPropsStayBare)
{
    const fur::Mesh m = characterOnPlatform();
    EXPECT_TRUE(fur::partSkinned(m, 0));
    EXPECT_FALSE(fur::partSkinned(m, 1));
    EXPECT_EQ(fur::defaultBareParts(m), (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(fur::bareParts(m, {}, {}), (std::vector<std::uint32_t>{1}))
        << "no assignment given: the default";
    // An assignment given replaces the default, whichever list it is.
    EXPECT_EQ(fur::bareParts(m, {"Platform"}, {}), (std::vector<std::uint32_t>{0}));
    EXPECT_EQ(fur::bareParts(m, {}, {"Body"}), (std::vector<std::uint32_t>{0}));
    // Every part skinned, or none: fur everywhere.
    EXPECT_TRUE(fur::defaultBareParts(characterOnPlatform(true)).empty());
    fur::Mesh still = characterOnPlatform();
    still.deformation = {};
    EXPECT_TRUE(fur::defaultBareParts(still).empty());
}

TEST(FurParts, TheFittedFurScaleGoesByTheFurredPartsNotTheProps)
{
    const fur::Mesh m = characterOnPlatform();
    // The body's box: (-1, 0, 0) .. (1, 1, 0), radius sqrt(1 + 0.25) = 1.118.
    const fur::Bounds body = fur::furredBounds(m, {1});
    EXPECT_EQ(body.min, glm::dvec3(-1, 0, 0));
    EXPECT_EQ(body.max, glm::dvec3(1, 1, 0));
    EXPECT_NEAR(fur::FurScale{}.resolve(m, {1}), std::sqrt(1.25) / fur::kDemoBoxRadius, 1e-12);
    // The whole file's sphere (the platform's 40 units) would make the fur
    // about 25 times as long.
    EXPECT_GT(fur::FurScale{}.resolve(m, {}) / fur::FurScale{}.resolve(m, {1}), 20.0);
    // Every part bare: the whole mesh, as before parts had fur of their own.
    EXPECT_EQ(fur::furredBounds(m, {0, 1}).max, m.bounds().max);
    // In a pose: the body's vertices carried by the palette, the platform left out.
    fur::Pose pose;
    pose.palette = {glm::translate(glm::dmat4(1.0), glm::dvec3(0, 10, 0))};
    const fur::Bounds posed = fur::furredBounds(m, {1}, pose);
    EXPECT_LE(posed.max.x, 1.0 + 1e-9) << "the platform's 20 is not in it";
    EXPECT_GE(posed.max.y, 11.0 - 1e-9) << "the weighted vertex's box carried 10 up";
}
