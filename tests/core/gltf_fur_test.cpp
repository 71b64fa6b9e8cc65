// FURSTUDIO_shell_fur read back from a mesh's materials, and the
// extension's schema against the preset table (docs/gltf-extension.md).

#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/exchange/gltf_fur.hpp>
#include <fur/image/image_io.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/preset/preset_io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>

using testing::HasSubstr;
using testing::Not;

namespace {

// Two parts, "Body" with material 0 and "Stand" with material 1.
fur::Mesh twoParts()
{
    fur::Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.normals.assign(4, {0, 0, 1});
    mesh.uvs.assign(4, {0, 0});
    mesh.indices = {0, 1, 2, 0, 2, 3};
    mesh.parts = {{0, 3, 0, "Body", "BodyMesh", 0, 0}, {3, 3, 1, "Stand", "StandMesh", 1, 0}};
    mesh.materials.resize(2);
    mesh.materials[0].name = "Coat";
    mesh.materials[1].name = "Wood";
    return mesh;
}

nlohmann::json extensionOf(const std::string& preset, double furScale)
{
    return {{"preset", nlohmann::json::parse(fur::presetToJson(*fur::findBuiltinPreset(preset)))},
            {"furScale", furScale}};
}

fur::MaterialFur furOf(const nlohmann::json& extension)
{
    fur::MaterialFur fur;
    fur.extension = extension.dump();
    return fur;
}

std::string errorOf(const fur::Mesh& mesh)
{
    try {
        fur::readEmbeddedFur(mesh, "char.glb");
    } catch (const fur::Error& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(GltfFur, AMeshWithoutTheExtensionHasNoEmbeddedFur)
{
    EXPECT_FALSE(fur::readEmbeddedFur(twoParts(), "char.glb").has_value());
}

TEST(GltfFur, TheFurredMaterialsPartsHaveFurAndTheRestAreBare)
{
    fur::Mesh mesh = twoParts();
    mesh.materials[0].fur = furOf(extensionOf("cow", 0.02));
    const std::optional<fur::EmbeddedFur> fur = fur::readEmbeddedFur(mesh, "char.glb");
    ASSERT_TRUE(fur.has_value());
    EXPECT_EQ(fur->preset, *fur::findBuiltinPreset("cow"));
    EXPECT_DOUBLE_EQ(fur->furScale, 0.02);
    EXPECT_EQ(fur->bareParts, std::vector<std::uint32_t>{1});
    EXPECT_TRUE(fur->warnings.empty());

    // Two materials of different fur: one preset draws them, and the user hears so.
    mesh.materials[1].fur = furOf(extensionOf("moss", 0.02));
    const std::optional<fur::EmbeddedFur> both = fur::readEmbeddedFur(mesh, "char.glb");
    ASSERT_TRUE(both.has_value());
    EXPECT_EQ(both->preset.name, "Cow");
    EXPECT_TRUE(both->bareParts.empty());
    ASSERT_EQ(both->warnings.size(), 1u);
    EXPECT_THAT(both->warnings[0], HasSubstr("materials 0 and 1 carry different fur"));
}

TEST(GltfFur, ABadExtensionIsRefusedNamingWhereAndWhy)
{
    fur::Mesh mesh = twoParts();
    const std::string at = "char.glb: /materials/0/extensions/FURSTUDIO_shell_fur";

    mesh.materials[0].fur = furOf({{"preset", extensionOf("cow", 1)["preset"]}});
    EXPECT_THAT(errorOf(mesh), HasSubstr(at + "/furScale: not a number above 0"));
    mesh.materials[0].fur = furOf(extensionOf("cow", -2));
    EXPECT_THAT(errorOf(mesh), HasSubstr("/furScale: not a number above 0"));
    mesh.materials[0].fur = furOf({{"furScale", 1}});
    EXPECT_THAT(errorOf(mesh), HasSubstr(at + ": not an object with a \"preset\" object"));

    // The preset's own rules, at the preset's JSON path.
    nlohmann::json bad = extensionOf("cow", 1);
    bad["preset"]["shells"]["layers"] = 100000;
    mesh.materials[0].fur = furOf(bad);
    EXPECT_THAT(errorOf(mesh), HasSubstr(at + "/preset"));
    EXPECT_THAT(errorOf(mesh), HasSubstr("/shells/layers"));

    // A slot naming a texture the importer could not follow.
    nlohmann::json texture = extensionOf("cow", 1);
    texture["preset"]["textures"]["alpha"] = {{"texture", {{"index", 7}}}};
    fur::MaterialFur withTexture = furOf(texture);
    withTexture.images.push_back({"alpha", -1, "texture 7 is not in the file's texture list"});
    mesh.materials[0].fur = withTexture;
    EXPECT_THAT(errorOf(mesh),
                HasSubstr(at + "/preset/textures/alpha: texture 7 is not in the file's texture list"));
}

TEST(GltfFur, AnEmbeddedImageBecomesAFileNamedByItsContent)
{
    furtest::TempDir dir;
    setenv("FUR_EMBEDDED_TEXTURES", dir.file("cache").c_str(), 1);
    fur::Mesh mesh = twoParts();
    // A 1 x 1 PNG, as the exporter embeds one.
    fur::Image pixel(1, 1, 3);
    pixel.pixels = {1.0f, 0.5f, 0.0f};
    fur::writePng(pixel, dir.file("pixel.png"));
    const std::string bytes = furtest::readFile(dir.file("pixel.png"));
    fur::MeshImage image;
    image.bytes = std::make_shared<const std::vector<unsigned char>>(bytes.begin(), bytes.end());
    mesh.images.push_back(image);
    nlohmann::json extension = extensionOf("leopard", 1);
    extension["preset"]["textures"]["diffuse"] = {{"texture", {{"index", 0}}}};
    fur::MaterialFur fur = furOf(extension);
    fur.images.push_back({"diffuse", 0, ""});
    mesh.materials[0].fur = fur;

    const std::optional<fur::EmbeddedFur> read = fur::readEmbeddedFur(mesh, "char.glb");
    ASSERT_TRUE(read.has_value());
    const fur::TextureSlot& slot = read->preset.textures.diffuse;
    ASSERT_EQ(slot.kind, fur::TextureSlot::Kind::File);
    EXPECT_THAT(slot.file, testing::StartsWith(dir.file("cache") + "/"));
    EXPECT_EQ(furtest::readFile(slot.file), bytes);
    // Read again: the same file, not a second one.
    EXPECT_EQ(fur::readEmbeddedFur(mesh, "char.glb")->preset.textures.diffuse.file, slot.file);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.file("cache")),
                            std::filesystem::directory_iterator()),
              1);
    unsetenv("FUR_EMBEDDED_TEXTURES");
}

TEST(GltfFur, TheSchemaHoldsEveryFieldOfTheTableWithItsRange)
{
    const nlohmann::json schema = nlohmann::json::parse(fur::furExtensionSchema());
    const nlohmann::json& preset = schema["properties"]["preset"];
    for (const fur::PresetField& field : fur::presetFields()) {
        SCOPED_TRACE(std::string(field.path));
        const nlohmann::json* at = &preset;
        const std::string path(field.path);
        for (std::size_t from = 1, slash; from <= path.size(); from = slash + 1) {
            slash = path.find('/', from);
            if (slash == std::string::npos)
                slash = path.size();
            ASSERT_TRUE((*at)["properties"].contains(path.substr(from, slash - from)));
            at = &(*at)["properties"][path.substr(from, slash - from)];
        }
        if (field.type == fur::FieldType::Number || field.type == fur::FieldType::Integer) {
            EXPECT_EQ((*at)["minimum"].get<double>(), field.range.min);
            EXPECT_EQ((*at)["maximum"].get<double>(), field.range.max);
        }
    }
    // The blocks a preset may leave out are not required; the rest are.
    const nlohmann::json& required = preset["required"];
    EXPECT_THAT(required.dump(), HasSubstr("\"shells\""));
    EXPECT_THAT(required.dump(), HasSubstr("\"textures\""));
    EXPECT_THAT(required.dump(), Not(HasSubstr("\"shading\"")));
    EXPECT_THAT(preset["properties"]["shells"]["required"].dump(), HasSubstr("\"layers\""));
    EXPECT_THAT(preset["properties"]["shells"]["required"].dump(), Not(HasSubstr("\"count\"")));
}

// docs/gltf/FURSTUDIO_shell_fur.schema.json is the one the table makes;
// FUR_UPDATE_DOCS=1 writes it anew.
TEST(GltfFur, TheDocsSchemaIsTheOneTheTableMakes)
{
    const std::string path = std::string(FUR_SOURCE_DIR) + "/docs/gltf/FURSTUDIO_shell_fur.schema.json";
    const std::string made = fur::furExtensionSchema();
    if (std::getenv("FUR_UPDATE_DOCS"))
        furtest::writeFile(path, made);
    EXPECT_EQ(furtest::readFile(path), made)
        << "regenerate with FUR_UPDATE_DOCS=1 fur_core_tests --gtest_filter='GltfFur.TheDocsSchema*'";
}
