// Scene files (fur/scene/scene_file.hpp, docs/scene-format.md): every field
// read back as written, files relative to the scene's folder, an embedded
// preset and stage, and bad files refused naming the file and the place.

#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/scene/scene_file.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

using testing::HasSubstr;

namespace {

std::string failure(const std::string& text)
{
    try {
        fur::parseScene(text, "bad.furscene", "/nonexistent");
    } catch (const fur::Error& e) {
        return e.what();
    }
    return "(no error)";
}

const std::string kHead = R"({"format": "fur-studio-scene", "version": 1, )";

} // namespace

TEST(SceneFile, EveryFieldReadsBackAsWrittenWithFilesRelativeToTheScene)
{
    furtest::TempDir dir;
    std::filesystem::create_directories(dir.file("meshes"));
    furtest::writeFile(dir.file("meshes/fox.glb"), "not read here");
    furtest::writeFile(dir.file("wolf.json"), "not read here");
    fur::SceneFile scene;
    scene.preset = dir.file("wolf.json");
    scene.mesh = dir.file("meshes/fox.glb");
    scene.furOff = {"Platform", "Sword"};
    scene.furScale = "2.5";
    scene.animation = fur::SceneAnimation{"Walk", 0.4};
    scene.time = 3.25;
    scene.turntable = true;
    scene.camera = fur::SceneCamera{{10.0, -20.0, 5.5}, {0.0, 0.0, 1.0}, 35.0};
    fur::Stage stage = fur::defaultStage();
    stage.lights.pop_back();
    stage.lights.front().intensity = 2.0;
    scene.stage = stage;
    scene.background = glm::dvec3(0.1, 0.2, 0.3);
    fur::saveSceneFile(scene, dir.file("fox.furscene"));
    const std::string text = furtest::readFile(dir.file("fox.furscene"));
    // Files beside the scene are written relative to it.
    EXPECT_THAT(text, HasSubstr("\"preset\": \"wolf.json\""));
    EXPECT_THAT(text, HasSubstr("\"mesh\": \"meshes/fox.glb\""));
    EXPECT_THAT(text, HasSubstr("\"furScale\": 2.5"));
    const fur::SceneFile read = fur::loadSceneFile(dir.file("fox.furscene"));
    EXPECT_EQ(read, scene);
    // The folder copied as one: the copy reads the files beside it.
    std::filesystem::create_directories(dir.file("copy/meshes"));
    for (const char* f : {"fox.furscene", "wolf.json", "meshes/fox.glb"})
        std::filesystem::copy_file(dir.file(f), dir.file(std::string("copy/") + f));
    const fur::SceneFile copied = fur::loadSceneFile(dir.file("copy/fox.furscene"));
    EXPECT_EQ(copied.mesh, dir.file("copy/meshes/fox.glb"));
    EXPECT_EQ(copied.preset, dir.file("copy/wolf.json"));
}

TEST(SceneFile, BuiltInNamesStayNamesAndAnEmbeddedPresetsTexturesAreTheScenesFolders)
{
    furtest::TempDir dir;
    fur::SceneFile scene;
    scene.preset = "leopard";
    scene.mesh = "critter";
    fur::saveSceneFile(scene, dir.file("a.furscene"));
    const fur::SceneFile read = fur::loadSceneFile(dir.file("a.furscene"));
    EXPECT_EQ(read.preset, "leopard");
    EXPECT_EQ(read.mesh, "critter");
    EXPECT_FALSE(read.camera);
    EXPECT_FALSE(read.stage);
    // Embedded: its texture files as the scene's folder holds them.
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.textures.diffuse = fur::TextureSlot::fromFile(dir.file("tex/coat.png"));
    scene.embeddedPreset = preset;
    scene.preset.clear();
    fur::saveSceneFile(scene, dir.file("b.furscene"));
    EXPECT_THAT(furtest::readFile(dir.file("b.furscene")), HasSubstr("\"file\": \"tex/coat.png\""));
    const fur::SceneFile embedded = fur::loadSceneFile(dir.file("b.furscene"));
    ASSERT_TRUE(embedded.embeddedPreset);
    EXPECT_EQ(embedded.embeddedPreset->textures.diffuse.file, dir.file("tex/coat.png"));
    EXPECT_EQ(embedded, scene);
}

TEST(SceneFile, BadInputNamesTheFileAndThePlace)
{
    EXPECT_THAT(failure(R"({"format": "fur-studio-preset", "version": 1, "preset": "leopard"})"),
                HasSubstr("bad.furscene: /format"));
    EXPECT_THAT(failure(R"({"format": "fur-studio-scene", "version": 2, "preset": "leopard"})"),
                HasSubstr("version 2 is not supported"));
    EXPECT_THAT(failure(kHead + R"("mesh": "box"})"), HasSubstr("preset"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "hello": 1})"), HasSubstr("hello"));
    EXPECT_THAT(failure(kHead + R"("preset": "")"), HasSubstr("bad.furscene"));
    EXPECT_THAT(failure(kHead + R"("preset": "", "mesh": "box"})"),
                HasSubstr("/preset: the name or path is empty"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "furScale": "big"})"), HasSubstr("/furScale"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "furScale": -1})"), HasSubstr("/furScale"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "furOff": ["Base", ""]})"), HasSubstr("/furOff/1"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "animation": {"time": 1}})"),
                HasSubstr("/animation"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})"),
                HasSubstr("/camera/target: the camera's eye and target are the same point"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "camera": {"eye": [1, 2], "target": [0, 0, 0]}})"),
                HasSubstr("/camera/eye"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "background": [0.5, 2, 0]})"),
                HasSubstr("/background"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "stage": "stage.json"})"),
                HasSubstr("/stage: expected a stage object"));
    EXPECT_THAT(failure(kHead + R"("preset": "leopard", "stage": {"format": "fur-studio-stage", "version": 1,
                                  "lights": [], "ambient": {"type": "sun"}}})"),
                HasSubstr("bad.furscene (its stage): /ambient/type"));
    EXPECT_THAT(failure(kHead + R"("preset": {"format": "fur-studio-preset", "version": 1}})"),
                HasSubstr("bad.furscene (its embedded preset)"));
    EXPECT_THAT(failure("{\"preset\": [" + std::string(1000, '[')), HasSubstr("nested deeper"));
    EXPECT_TRUE(fur::isScenePath("a/Fox.FurScene"));
    EXPECT_FALSE(fur::isScenePath("fox.json"));
}
