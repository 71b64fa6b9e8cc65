// fur export --gltf: the fur taken out in a glTF binary that the Khronos
// validator passes, and read back by fur render into the same frame
// (docs/gltf-extension.md).

#include "cli_run.hpp"

#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_io.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/preset/builtin_presets.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

using furtest::CliRun;
using furtest::runFur;
using testing::HasSubstr;

namespace {

// The Khronos validator's verdict on `file` (tests/gltf/validate.mjs, the
// validator installed into build/npm/gltf-tests by scripts/install-deps): no error
// and no warning; and its fur extensions hold to the schema of
// docs/gltf/FURSTUDIO_shell_fur.schema.json.
void expectValid(const std::string& file, const std::filesystem::path& dir)
{
    const std::string npm = std::string(FUR_SOURCE_DIR) + "/build/npm/gltf-tests";
    ASSERT_TRUE(std::filesystem::exists(npm + "/node_modules/gltf-validator"))
        << npm << " has no gltf-validator: scripts/install-deps installs it";
    const CliRun r = furtest::runCommand("FUR_GLTF_NPM='" + npm +
                                             "' node '" FUR_SOURCE_DIR
                                             "/tests/gltf/validate.mjs' --schema '" FUR_SOURCE_DIR
                                             "/docs/gltf/FURSTUDIO_shell_fur.schema.json' '" +
                                             file + "'",
                                         dir);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr(": 0 errors, 0 warnings")) << r.output;
    EXPECT_THAT(r.output, testing::ContainsRegex(": [1-9][0-9]* FURSTUDIO_shell_fur object\\(s\\) checked"))
        << r.output;
}

// The JSON chunk of a GLB.
nlohmann::json glbJson(const std::string& file)
{
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_GE(bytes.size(), 20u);
    std::uint32_t length = 0;
    for (int i = 0; i < 4; ++i)
        length |= std::uint32_t(static_cast<unsigned char>(bytes[std::size_t(12 + i)])) << (8 * i);
    return nlohmann::json::parse(bytes.substr(20, length));
}

// The largest difference of any channel of two frames, in 1/255.
double largestDifference(const std::string& a, const std::string& b)
{
    const fur::Image x = fur::loadImage(a).image;
    return fur::compareImages(x, fur::loadImage(b).image, x.channels).maxAbs * 255.0;
}

// Pixels that differ from the render's background, grey 0.3, by more than 2/255.
std::size_t changedPixels(const std::string& file)
{
    const fur::Image im = fur::loadImage(file).image;
    std::size_t n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            n += std::abs(im.at(x, y, 0) - 0.3f) > 2.0f / 255.0f;
    return n;
}

} // namespace

TEST(GltfExport, EveryBuiltinPresetRoundTripsOnTheBoxIntoTheSameFrame)
{
    furtest::TempDir dir;
    for (const fur::BuiltinPreset& p : fur::builtinPresets()) {
        SCOPED_TRACE(p.id);
        const std::string glb = p.id + ".glb";
        const CliRun exported = runFur("export " + p.id + " --gltf " + glb, dir.path());
        ASSERT_EQ(exported.exitCode, 0) << exported.output;
        EXPECT_THAT(exported.output, HasSubstr("on 1 material(s) of box, fur scale 1 "));
        expectValid(glb, dir.path());

        // The extension holds the preset, its images in the GLB; sheen beside it.
        const nlohmann::json doc = glbJson(dir.file(glb));
        const nlohmann::json& material = doc["materials"][0];
        ASSERT_TRUE(material["extensions"].contains("FURSTUDIO_shell_fur")) << material.dump();
        const nlohmann::json& fur = material["extensions"]["FURSTUDIO_shell_fur"];
        EXPECT_EQ(fur["preset"]["name"], p.name);
        EXPECT_EQ(fur["furScale"], 1.0);
        EXPECT_EQ(fur["up"], nlohmann::json::array({0.0, 0.0, 1.0}));
        for (const auto& [slot, value] : fur["preset"]["textures"].items()) {
            if (!value.is_object() || !value.contains("texture"))
                continue;
            const nlohmann::json& texture = doc["textures"][value["texture"]["index"].get<std::size_t>()];
            EXPECT_TRUE(doc["images"][texture["source"].get<std::size_t>()].contains("bufferView")) << slot;
        }
        EXPECT_TRUE(material["extensions"].contains("KHR_materials_sheen"));
        EXPECT_THAT(doc["extensionsUsed"].dump(), HasSubstr("FURSTUDIO_shell_fur"));
        EXPECT_FALSE(doc.contains("extensionsRequired"));

        // No --preset: the embedded fur, where the box drew it, at a time
        // the wind has moved it.
        const std::string flags = " --camera demo --time 1.3 --size 96x96 --out ";
        ASSERT_EQ(runFur("render --preset " + p.id + flags + "before.png", dir.path()).exitCode, 0);
        const CliRun after = runFur("render --mesh " + glb + flags + "after.png", dir.path());
        ASSERT_EQ(after.exitCode, 0) << after.output;
        EXPECT_GT(changedPixels(dir.file("after.png")), 96u * 96u / 10u);
        EXPECT_LE(largestDifference(dir.file("before.png"), dir.file("after.png")), 1.0);
    }
}

TEST(GltfExport, ACharacterKeepsItsRigAndItsPropStaysBare)
{
    furtest::TempDir dir;
    furtest::CylinderOptions withPlatform;
    withPlatform.platform = true;
    withPlatform.strict = true;
    furtest::writeBendingCylinder(dir.file("stand.gltf"), withPlatform);
    const CliRun exported = runFur("export silky-fur --mesh stand.gltf --gltf stand.glb", dir.path());
    ASSERT_EQ(exported.exitCode, 0) << exported.output;
    expectValid("stand.glb", dir.path());

    // Everything the file had is there: the skin, its three clips, the parts.
    const CliRun before = runFur("info stand.gltf", dir.path());
    const CliRun after = runFur("info stand.glb", dir.path());
    ASSERT_EQ(after.exitCode, 0) << after.output;
    for (const char* line :
         {"skin 0:     'Rig', 2 joints", "clip 0:     'Bend', 2 s, 1 channels (1 rotation)",
          "clip 1:     'Sway'", "clip 2:     'Hop', 1 s, 1 channels (1 translation)", "vertices:   "}) {
        EXPECT_THAT(before.output, HasSubstr(line));
        EXPECT_THAT(after.output, HasSubstr(line));
    }
    EXPECT_THAT(after.output, HasSubstr("embedded:   fur 'Silky Fur'"));
    EXPECT_THAT(after.output, HasSubstr("bare: 'Platform'"));
    // The body had no material: it got one, and the prop's has no fur.
    const nlohmann::json doc = glbJson(dir.file("stand.glb"));
    int furred = 0;
    for (const nlohmann::json& m : doc["materials"])
        furred += m.contains("extensions") && m["extensions"].contains("FURSTUDIO_shell_fur");
    EXPECT_EQ(furred, 1);

    // Posed by a clip at two times, lit: the same frames as the preset on the file.
    for (const char* time : {"0.5", "1.25"}) {
        SCOPED_TRACE(time);
        const std::string flags =
            std::string(" --animation Bend --time ") + time + " --size 96x96 --stats --out ";
        const CliRun a = runFur("render --preset silky-fur --mesh stand.gltf" + flags + "a.png", dir.path());
        const CliRun b = runFur("render --mesh stand.glb" + flags + "b.png", dir.path());
        ASSERT_EQ(b.exitCode, 0) << b.output;
        EXPECT_THAT(b.output, HasSubstr("parts:      1 of 2"));
        EXPECT_THAT(b.output, HasSubstr("preset:     Silky Fur"));
        EXPECT_GT(changedPixels(dir.file("b.png")), 96u * 96u / 20u);
        EXPECT_LE(largestDifference(dir.file("a.png"), dir.file("b.png")), 1.0);
    }
    // Another preset named on the command line wins over the embedded one.
    const CliRun other =
        runFur("render --mesh stand.glb --preset moss --size 32x32 --stats --out c.png", dir.path());
    EXPECT_THAT(other.output, HasSubstr("preset:     Moss"));
}

TEST(GltfExport, FilesBesideTheGltfMoveIntoTheOneBinary)
{
    // Buffers and the floor's image in files beside a .gltf: the .glb alone,
    // moved to another folder, draws the same textured floor.
    furtest::TempDir dir;
    furtest::writeTexturedTowerOnGround(dir.file("scene.gltf"), furtest::Storage::External,
                                        furtest::FloorImage::FileBeside);
    const CliRun exported =
        runFur("export leopard --mesh scene.gltf --fur-off Ground --gltf out/tower.glb", dir.path());
    ASSERT_EQ(exported.exitCode, 0) << exported.output;
    expectValid("out/tower.glb", dir.path());
    const nlohmann::json doc = glbJson(dir.file("out/tower.glb"));
    EXPECT_EQ(doc["buffers"].size(), 1u);
    EXPECT_FALSE(doc["buffers"][0].contains("uri"));
    for (const nlohmann::json& image : doc["images"])
        EXPECT_FALSE(image.contains("uri")) << image.dump();

    const std::string flags = " --size 96x96 --stats --out ";
    ASSERT_EQ(
        runFur("render --preset leopard --mesh scene.gltf --fur-off Ground" + flags + "a.png", dir.path())
            .exitCode,
        0);
    const CliRun b = runFur("render --mesh tower.glb" + flags + "../b.png", dir.path() / "out");
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_THAT(b.output, HasSubstr("parts:      1 of 2"));
    EXPECT_LE(largestDifference(dir.file("a.png"), dir.file("b.png")), 1.0);
}

TEST(GltfExport, RefusesWhatItCannotWrite)
{
    furtest::TempDir dir;
    furtest::writeTowerOnGround(dir.file("scene.gltf"));
    furtest::expectFailure("export leopard", dir.path(), 2,
                           "--out DIR (a bundle), --gltf FILE.glb or --web DIR");
    furtest::expectFailure("export leopard --out b --gltf a.glb", dir.path(), 2, "one of them");
    furtest::expectFailure("export leopard --out b --mesh sphere", dir.path(), 2, "go with --gltf");
    furtest::expectFailure("export leopard --mesh scene.gltf --fur-off Nothing --gltf a.glb", dir.path(), 2,
                           "matches no node, mesh or material");
    furtest::expectFailure("export leopard --mesh missing.gltf --gltf a.glb", dir.path(), 1, "missing.gltf");
    EXPECT_FALSE(std::filesystem::exists(dir.file("a.glb")));
}

TEST(GltfExport, AMaterialSharedWithABarePartIsCopiedForTheFurredOne)
{
    // The tower and its ground drawn with one material, the ground bare:
    // the tower's primitive gets a furred copy, the ground keeps the original.
    furtest::TempDir dir;
    furtest::writeTowerOnGround(dir.file("scene.gltf"));
    nlohmann::json scene = nlohmann::json::parse(furtest::readFile(dir.file("scene.gltf")));
    for (nlohmann::json& mesh : scene["meshes"])
        mesh["primitives"][0]["material"] = 0;
    furtest::writeFile(dir.file("shared.gltf"), scene.dump());

    const CliRun exported =
        runFur("export moss --mesh shared.gltf --fur-off Ground --gltf out.glb", dir.path());
    ASSERT_EQ(exported.exitCode, 0) << exported.output;
    expectValid("out.glb", dir.path());
    const nlohmann::json doc = glbJson(dir.file("out.glb"));
    ASSERT_EQ(doc["materials"].size(), scene["materials"].size() + 1);
    const nlohmann::json& copy = doc["materials"].back();
    EXPECT_EQ(copy["name"], "Coat (fur)");
    EXPECT_TRUE(copy["extensions"].contains("FURSTUDIO_shell_fur"));
    EXPECT_FALSE(doc["materials"][0].contains("extensions"));
    const CliRun info = runFur("info out.glb", dir.path());
    EXPECT_THAT(info.output, HasSubstr("'Tower' / 'TowerMesh' / 'Coat (fur)'"));
    EXPECT_THAT(info.output, HasSubstr("'Ground' / 'Disc' / 'Coat'"));
    EXPECT_THAT(info.output, HasSubstr("bare: 'Ground'"));

    const std::string flags = " --size 96x96 --out ";
    ASSERT_EQ(runFur("render --preset moss --mesh shared.gltf --fur-off Ground" + flags + "a.png", dir.path())
                  .exitCode,
              0);
    ASSERT_EQ(runFur("render --mesh out.glb" + flags + "b.png", dir.path()).exitCode, 0);
    EXPECT_LE(largestDifference(dir.file("a.png"), dir.file("b.png")), 1.0);
}

TEST(GltfExport, MorphTargetsAndTheirClipComeAlong)
{
    furtest::TempDir dir;
    furtest::writeMorphingPlane(dir.file("plane.gltf"));
    const CliRun exported = runFur("export cow --mesh plane.gltf --gltf plane.glb", dir.path());
    ASSERT_EQ(exported.exitCode, 0) << exported.output;
    expectValid("plane.glb", dir.path());
    const CliRun info = runFur("info plane.glb", dir.path());
    EXPECT_THAT(info.output, HasSubstr("morph:      8 weights"));
    EXPECT_THAT(info.output, HasSubstr("clip 0:     'Ripple'"));
    const std::string flags = " --animation Ripple --time 0.7 --orbit-pitch 0.7 --size 96x96 --out ";
    ASSERT_EQ(runFur("render --preset cow --mesh plane.gltf" + flags + "a.png", dir.path()).exitCode, 0);
    ASSERT_EQ(runFur("render --mesh plane.glb" + flags + "b.png", dir.path()).exitCode, 0);
    EXPECT_GT(changedPixels(dir.file("b.png")),
              150u); // the orbit frames the plane small, with its bumps' reach
    EXPECT_LE(largestDifference(dir.file("a.png"), dir.file("b.png")), 1.0);
}
