#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sys/stat.h>

using testing::AllOf;
using testing::HasSubstr;

namespace {

std::string leopardText()
{
    return furtest::readFile(std::string(FUR_SOURCE_DIR) + "/presets/leopard.json");
}

// The leopard preset with one JSON value replaced (by JSON pointer).
std::string withValue(const std::string& pointer, const nlohmann::json& value)
{
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(leopardText());
    doc[nlohmann::ordered_json::json_pointer(pointer)] = value;
    return doc.dump(2);
}

std::string withoutKey(const std::string& parent, const std::string& key)
{
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(leopardText());
    doc[nlohmann::ordered_json::json_pointer(parent)].erase(key);
    return doc.dump(2);
}

std::string errorOf(const std::string& text, const std::string& source = "test.json")
{
    try {
        fur::parsePreset(text, source);
    } catch (const fur::Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected the preset to be rejected";
    return {};
}

} // namespace

TEST(BuiltinPresets, AreTheDemosFiveInOrderThenTheLitOnes)
{
    const auto& all = fur::builtinPresets();
    ASSERT_EQ(all.size(), 10u);
    const char* names[] = {"Leopard",    "Cow",      "Chick",      "Timber Wolf", "Moss",
                           "Curly Wool", "Lit Moss", "Shaggy Fur", "Silky Fur",   "Velvet Plush"};
    for (int i = 0; i < 10; ++i) {
        EXPECT_EQ(all[std::size_t(i)].name, names[i]);
        // The demo's five stay unlit (parity); the others are lit.
        EXPECT_EQ(fur::parsePreset(all[std::size_t(i)].json, "builtin").shading.lit(), i >= 5) << names[i];
    }
}

TEST(PresetJson, APresetWithoutShadingIsUnlitAndWrittenWithoutIt)
{
    const fur::Preset p = fur::parsePreset(leopardText(), "leopard.json");
    EXPECT_EQ(p.shading, fur::ShadingSettings{});
    EXPECT_EQ(p.shading.model, fur::ShadingModel::Unlit);
    EXPECT_EQ(fur::presetToJson(p), leopardText());
    EXPECT_EQ(fur::presetToJson(p).find("shading"), std::string::npos);
    // An explicit unlit block: the model alone (the defaults), or every
    // parameter, which an unlit preset keeps for when it is lit again.
    EXPECT_EQ(fur::parsePreset(withValue("/shading", {{"model", "unlit"}}), "x").shading,
              fur::ShadingSettings{});
    EXPECT_THAT(errorOf(withValue("/shading", {{"model", "unlit"}, {"wrap", 0.5}})),
                AllOf(HasSubstr("/shading"), HasSubstr("normalBlend")));
    fur::Preset kept = p;
    kept.shading = fur::findBuiltinPreset("silky-fur")->shading;
    kept.shading.model = fur::ShadingModel::Unlit;
    const std::string keptText = fur::presetToJson(kept);
    EXPECT_EQ(fur::parsePreset(keptText, "kept.json"), kept);
    EXPECT_EQ(fur::presetToJson(fur::parsePreset(keptText, "kept.json")), keptText);
}

TEST(PresetJson, EveryShadingFieldRoundTrips)
{
    fur::Preset p = fur::defaultPreset();
    fur::ShadingSettings& s = p.shading;
    s.model = fur::ShadingModel::Hair;
    s.normalBlend = 0.125;
    s.wrap = 0.75;
    s.primary = {{0.9, 0.8, 0.7}, 1.5, 200.0, 0.2};
    s.secondary = {{0.5, 0.4, 0.3}, 0.6, 12.0, -0.35};
    s.secondaryMask = fur::SpecularMask::Noise;
    s.maskScale = 7.5;
    s.maskSeed = 99;
    s.rimColour = {0.2, 0.3, 1.0};
    s.rimStrength = 2.0;
    s.rimPower = 4.5;
    s.rimFocus = 0.5;
    s.occlusion = 0.9;
    s.occlusionCurve = 3.0;
    const std::string text = fur::presetToJson(p);
    const fur::Preset back = fur::parsePreset(text, "lit.json");
    EXPECT_EQ(back, p);
    EXPECT_EQ(fur::presetToJson(back), text);
}

TEST(PresetJson, BadShadingValuesNameThePathAndTheRange)
{
    const nlohmann::json silk =
        nlohmann::json::parse(fur::builtinPresets()[6].json)["shading"]; // Silky Fur's block
    ASSERT_EQ(silk["model"], "hair");
    const auto withShading = [&](const std::string& pointer, const nlohmann::json& value) {
        nlohmann::json block = silk;
        block[nlohmann::json::json_pointer(pointer)] = value;
        return withValue("/shading", block);
    };
    EXPECT_THAT(errorOf(withShading("/model", "phong")),
                AllOf(HasSubstr("/shading/model"), HasSubstr("\"phong\""), HasSubstr("\"hair\"")));
    EXPECT_THAT(errorOf(withShading("/normalBlend", 1.5)),
                AllOf(HasSubstr("/shading/normalBlend"), HasSubstr("1.5"), HasSubstr("[0, 1]")));
    EXPECT_THAT(errorOf(withShading("/primary/exponent", 0.5)), HasSubstr("/shading/primary/exponent"));
    EXPECT_THAT(errorOf(withShading("/secondary/shift", -2.0)),
                AllOf(HasSubstr("/shading/secondary/shift"), HasSubstr("[-1, 1]")));
    EXPECT_THAT(errorOf(withShading("/secondaryMask/source", "stripes")),
                HasSubstr("/shading/secondaryMask/source"));
    EXPECT_THAT(errorOf(withShading("/rim/colour", nlohmann::json::array({1, 1}))),
                HasSubstr("/shading/rim/colour"));
    EXPECT_THAT(errorOf(withShading("/occlusion/curve", 0.0)), HasSubstr("/shading/occlusion/curve"));
    nlohmann::json missing = silk;
    missing.erase("rim");
    EXPECT_THAT(errorOf(withValue("/shading", missing)), AllOf(HasSubstr("/shading"), HasSubstr("rim")));
}

TEST(BuiltinPresets, CarryTheDemosExactNumbers)
{
    struct Row {
        const char* id;
        int layers;
        double thickness, waveScale;
        glm::dvec4 start, end;
    };
    const Row rows[] = {
        {"leopard", 20, 0.15, 0.5, {0.6, 0.6, 0.6, 1.0}, {1.0, 1.0, 1.0, 0.0}},
        {"cow", 10, 0.15, 0.2, {0.7, 0.7, 0.7, 1.0}, {1.0, 1.0, 1.0, 0.0}},
        {"chick", 13, 0.13, 0.12, {1.15, 1.15, 1.15, 1.0}, {0.95, 0.95, 0.95, 0.2}},
        {"timber-wolf", 20, 0.15, 0.3, {0.0, 0.0, 0.0, 1.0}, {1.0, 1.0, 1.0, 0.0}},
        {"moss", 7, 0.13, 0.0, {0.2, 0.2, 0.2, 1.0}, {1.0, 1.0, 1.0, 0.8}},
    };
    for (const Row& r : rows) {
        SCOPED_TRACE(r.id);
        const auto p = fur::findBuiltinPreset(r.id);
        ASSERT_TRUE(p.has_value());
        EXPECT_EQ(p->shells.layers, r.layers);
        EXPECT_EQ(p->shells.thickness, r.thickness);
        EXPECT_EQ(p->wind.waveScale, r.waveScale);
        EXPECT_EQ(p->wind.stiffness, 2.75);
        EXPECT_EQ(p->wind.wavePeriod, 1.5);
        EXPECT_EQ(p->wind.gustPeriod, 8.31);
        EXPECT_EQ(p->wind.gustDepth, 0.6);
        EXPECT_EQ(p->wind.strength, 0.0);
        EXPECT_EQ(p->ramp, fur::ColourRamp::twoStop(r.start, r.end));
        EXPECT_EQ(p->textures.diffuse.kind, fur::TextureSlot::Kind::Generator);
        EXPECT_EQ(p->textures.alpha.kind, fur::TextureSlot::Kind::Generator);
        EXPECT_FALSE(p->textures.mipmaps);
    }
}

TEST(BuiltinPresets, RoundTripByteForByte)
{
    for (const fur::BuiltinPreset& b : fur::builtinPresets()) {
        SCOPED_TRACE(b.id);
        const fur::Preset p = fur::parsePreset(b.json, b.id);
        EXPECT_EQ(fur::presetToJson(p), b.json);
        EXPECT_EQ(fur::parsePreset(fur::presetToJson(p), "again"), p);
    }
}

TEST(BuiltinPresets, LookUpByIdOrNameIgnoringCase)
{
    EXPECT_TRUE(fur::findBuiltinPreset("Timber Wolf").has_value());
    EXPECT_TRUE(fur::findBuiltinPreset("timber-wolf").has_value());
    EXPECT_TRUE(fur::findBuiltinPreset("LEOPARD").has_value());
    EXPECT_FALSE(fur::findBuiltinPreset("zebra").has_value());
    EXPECT_EQ(fur::defaultPreset().name, "Leopard");
}

TEST(PresetJson, EveryFieldRoundTrips)
{
    fur::Preset p = fur::defaultPreset();
    p.name = "Everything";
    p.shells = {57, 0.031, false};
    p.ramp = {{{0.0, {0.1, 0.2, 0.3, 1.0}}, {0.4, {2.5, 1.0, 0.5, 0.7}}, {1.0, {1.0, 1.0, 1.0, 0.0}}},
              fur::RampInterpolation::Smooth};
    p.textures.diffuse = fur::TextureSlot::fromFile("textures/fur diffuse.png");
    p.textures.alpha.generator.numbers["uneven"] = 0.0;
    p.textures.length = fur::TextureSlot::fromFile("len.exr");
    p.textures.length.channel = fur::MaskChannel::Luminance;
    p.textures.uvScale = {2.0, 3.5};
    p.textures.uvOffset = {0.25, -0.5};
    p.textures.mipmaps = true;
    p.wind = {1.25, 1.5, 2.0, 9.5, 0.3, {0.0, 1.0, 0.5}, 0.8, 1.7};
    p.length = {fur::LengthSource::Texture, 1.3, fur::LengthMapSpace::Mesh};
    p.lod = {true, 6, 0.75};
    const std::string text = fur::presetToJson(p);
    const fur::Preset back = fur::parsePreset(text, "everything.json");
    EXPECT_EQ(back, p);
    EXPECT_EQ(fur::presetToJson(back), text);
}

TEST(PresetJson, NegativeLayersNameThePathAndTheRange)
{
    const std::string e = errorOf(withValue("/shells/layers", -3), "presets/bad.json");
    EXPECT_THAT(e, AllOf(HasSubstr("presets/bad.json"), HasSubstr("/shells/layers"), HasSubstr("-3"),
                         HasSubstr("[1, 256]")));
}

TEST(PresetJson, AStringWhereANumberBelongs)
{
    const std::string e = errorOf(withValue("/shells/thickness", "thick"));
    EXPECT_THAT(e, AllOf(HasSubstr("/shells/thickness"), HasSubstr("expected a number"), HasSubstr("string"),
                         HasSubstr("\"thick\"")));
}

TEST(PresetJson, ANonIntegerLayerCount)
{
    EXPECT_THAT(errorOf(withValue("/shells/layers", 2.5)),
                AllOf(HasSubstr("/shells/layers"), HasSubstr("integer")));
}

TEST(PresetJson, OutOfRangeValuesEverywhere)
{
    struct Case {
        const char* pointer;
        nlohmann::json value;
        const char* expected;
    };
    const Case cases[] = {
        {"/shells/thickness", 0.0, "outside the allowed range"},
        {"/wind/stiffness", 17.0, "[0, 16]"},
        {"/wind/gustDepth", 1.5, "[0, 1]"},
        {"/wind/wavePeriod", 0.0, "outside"},
        {"/colour/stops/1/position", 1.5, "/colour/stops/1/position"},
        {"/colour/stops/0/rgba/2", 100.0, "/colour/stops/0/rgba/2"},
        {"/textures/uvScale/0", 0.0, "/textures/uvScale/0"},
        {"/lod/minShells", 0, "/lod/minShells"},
        {"/textures/alpha/size", 1, "/textures/alpha/size"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.pointer);
        EXPECT_THAT(errorOf(withValue(c.pointer, c.value)),
                    AllOf(HasSubstr(c.pointer), HasSubstr(c.expected)));
    }
}

TEST(PresetJson, WrongTypesAndChoices)
{
    EXPECT_THAT(errorOf(withValue("/shells/opacityCorrection", 1)),
                AllOf(HasSubstr("/shells/opacityCorrection"), HasSubstr("true or false")));
    EXPECT_THAT(errorOf(withValue("/colour/interpolation", "cubic")),
                AllOf(HasSubstr("/colour/interpolation"), HasSubstr("\"cubic\""), HasSubstr("\"linear\"")));
    EXPECT_THAT(errorOf(withValue("/length/source", "hair")), HasSubstr("/length/source"));
    EXPECT_THAT(errorOf(withValue("/wind/direction", nlohmann::json::array({1, 2}))),
                AllOf(HasSubstr("/wind/direction"), HasSubstr("array of 3 numbers")));
    EXPECT_THAT(errorOf(withValue("/colour/stops", nlohmann::json::array())), HasSubstr("/colour/stops"));
    EXPECT_THAT(errorOf(withValue("/textures/diffuse", 5)), HasSubstr("/textures/diffuse"));
}

TEST(PresetJson, UnknownGeneratorAndParameter)
{
    EXPECT_THAT(errorOf(withValue("/textures/diffuse/generator", "zebra")),
                AllOf(HasSubstr("/textures/diffuse/generator"), HasSubstr("zebra"), HasSubstr("leopard")));
    EXPECT_THAT(errorOf(withValue("/textures/alpha/params/bogus", 1.0)),
                AllOf(HasSubstr("/textures/alpha/params/bogus"), HasSubstr("bogus")));
}

TEST(PresetJson, MissingAndUnknownKeys)
{
    EXPECT_THAT(errorOf(withoutKey("/shells", "layers")), AllOf(HasSubstr("/shells"), HasSubstr("'layers'")));
    EXPECT_THAT(errorOf(withValue("/shells/layrs", 3)),
                AllOf(HasSubstr("/shells/layrs"), HasSubstr("unknown key")));
}

TEST(PresetJson, FormatAndVersion)
{
    EXPECT_THAT(errorOf(withValue("/format", "something-else")),
                AllOf(HasSubstr("/format"), HasSubstr("fur-studio-preset")));
    EXPECT_THAT(
        errorOf(withValue("/version", 2)),
        AllOf(HasSubstr("/version"), HasSubstr("version 2 is not supported"), HasSubstr("version 1")));
    EXPECT_THAT(errorOf(withValue("/version", "1")), HasSubstr("/version"));
}

TEST(PresetJson, SyntaxErrorsGiveLineAndColumn)
{
    const std::string e =
        errorOf("{\n  \"format\": \"fur-studio-preset\",\n  \"version\": 1,,\n}", "broken.json");
    EXPECT_THAT(
        e, AllOf(HasSubstr("broken.json"), HasSubstr("line 3"), HasSubstr("column 16"), HasSubstr("syntax")));
    EXPECT_THAT(errorOf("", "empty.json"), AllOf(HasSubstr("empty.json"), HasSubstr("line 1")));
}

TEST(PresetJson, NumbersBeyondADoubleAreAnErrorNotACrash)
{
    // Found by fuzz_preset: nlohmann throws out_of_range, not parse_error, here.
    const std::string e = errorOf("{\"format\": 3E333333333}", "huge.json");
    EXPECT_THAT(e, AllOf(HasSubstr("huge.json"), HasSubstr("number overflow")));
}

TEST(PresetJson, DeepNestingIsRefusedBeforeAnythingRecurses)
{
    // 100,000 nested arrays crashed `fur validate` and the editor (exit 139):
    // the error message's dump() of the value recursed once per level.
    const std::string arrays = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_THAT(errorOf(arrays, "deep.json"),
                AllOf(HasSubstr("deep.json"), HasSubstr("line 1, column 129"), HasSubstr("deeper than 128")));
    std::string objects;
    for (int i = 0; i < 50000; ++i)
        objects += "{\"a\":";
    objects += "1" + std::string(50000, '}');
    EXPECT_THAT(errorOf(objects, "objects.json"),
                AllOf(HasSubstr("objects.json"), HasSubstr("deeper than 128")));
    // Brackets inside strings are not nesting; 128 levels are allowed.
    EXPECT_THAT(errorOf("[\"" + std::string(1000, '[') + "\"]"), HasSubstr("expected an object"));
    EXPECT_THAT(errorOf(std::string(128, '[') + std::string(128, ']')), HasSubstr("expected an object"));
}

TEST(PresetJson, ErrorMessagesQuoteABoundedExcerpt)
{
    // A value of 200,000 elements is quoted by its first characters only.
    nlohmann::json big = nlohmann::json::array();
    for (int i = 0; i < 200000; ++i)
        big.push_back(i);
    const std::string e = errorOf(withValue("/shells/layers", big));
    EXPECT_THAT(e, AllOf(HasSubstr("/shells/layers"), HasSubstr("array [0,1,2,3"), HasSubstr("...")));
    EXPECT_LT(e.size(), 300u);
    const std::string s = errorOf(withValue("/shells/layers", std::string(100000, 'x')));
    EXPECT_LT(s.size(), 300u);
    // Cut where a character's bytes go on (here two-byte "é" at every odd
    // offset, and the 61st byte continuing one): the excerpt ends before it,
    // valid UTF-8, and the error is the preset's, not the JSON library's.
    for (const int lead : {0, 1}) {
        SCOPED_TRACE(lead);
        std::string accents(std::size_t(lead), 'a');
        for (int i = 0; i < 200; ++i)
            accents += "\xc3\xa9";
        const std::string u = errorOf(withValue("/shells/layers", accents));
        EXPECT_THAT(u, AllOf(HasSubstr("/shells/layers"), HasSubstr("string \"")));
        EXPECT_LT(u.size(), 300u);
        EXPECT_NO_THROW((void)nlohmann::json(u).dump()) << "the message is valid UTF-8";
    }
}

TEST(PresetJson, StrengthNeedsADirection)
{
    std::string text = withValue("/wind/strength", 1.0);
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(text);
    doc["wind"]["direction"] = {0.0, 0.0, 0.0};
    EXPECT_THAT(errorOf(doc.dump()), HasSubstr("/wind/direction"));
}

TEST(PresetFile, MissingFileIsNamed)
{
    try {
        fur::loadPresetFile("/nonexistent/fur.json");
        FAIL();
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("/nonexistent/fur.json"));
    }
}

TEST(PresetFile, SaveThenLoad)
{
    furtest::TempDir dir;
    const fur::Preset p = *fur::findBuiltinPreset("chick");
    fur::savePresetFile(p, dir.file("chick.json"));
    EXPECT_EQ(fur::loadPresetFile(dir.file("chick.json")), p);
    // No temporary files left behind.
    int entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path()))
        ++entries;
    EXPECT_EQ(entries, 1);
}

TEST(PresetFile, AFailedSaveLeavesTheOldFileIntact)
{
    if (::geteuid() == 0)
        GTEST_SKIP() << "root ignores folder permissions; the failure below cannot be provoked";
    furtest::TempDir dir;
    const std::string path = dir.file("keep.json");
    const fur::Preset old = *fur::findBuiltinPreset("cow");
    fur::savePresetFile(old, path);
    const std::string before = furtest::readFile(path);
    ::chmod(dir.path().c_str(), 0555); // no new files in the folder
    fur::Preset changed = old;
    changed.name = "Changed";
    EXPECT_THROW(fur::savePresetFile(changed, path), fur::Error);
    ::chmod(dir.path().c_str(), 0755);
    EXPECT_EQ(furtest::readFile(path), before);
}

TEST(PresetFile, AFailedSaveIntoAMissingFolderNamesTheFile)
{
    try {
        fur::savePresetFile(fur::defaultPreset(), "/nonexistent-folder/x.json");
        FAIL();
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("/nonexistent-folder/x.json"));
    }
}

TEST(PresetFile, ReplacingAFileThatIsADirectoryFailsCleanly)
{
    // A failure at the rename step (works as root too): the target is a folder.
    furtest::TempDir dir;
    std::filesystem::create_directory(dir.path() / "taken.json");
    std::filesystem::create_directory(dir.path() / "taken.json" / "child");
    EXPECT_THROW(fur::savePresetFile(fur::defaultPreset(), dir.file("taken.json")), fur::Error);
    int entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path()))
        ++entries;
    EXPECT_EQ(entries, 1) << "the temporary file must be removed";
}

TEST(PresetFile, TexturePathsAreRelativeToThePresetFile)
{
    EXPECT_EQ(fur::resolvePresetRelativePath("tex/a.png", "/home/u/presets/x.json"),
              "/home/u/presets/tex/a.png");
    EXPECT_EQ(fur::resolvePresetRelativePath("../a.png", "/home/u/presets/x.json"), "/home/u/a.png");
    EXPECT_EQ(fur::resolvePresetRelativePath("/abs/a.png", "/home/u/presets/x.json"), "/abs/a.png");
    EXPECT_EQ(fur::makePresetRelativePath("/home/u/presets/tex/a.png", "/home/u/presets/x.json"),
              "tex/a.png");
    EXPECT_EQ(fur::makePresetRelativePath("/home/u/a.png", "/home/u/presets/x.json"), "../a.png");
}

TEST(PresetFile, SaveAsElsewhereKeepsNamingTheSameFiles)
{
    fur::Preset p;
    p.textures.diffuse = fur::TextureSlot::fromFile("tex/fur.png");
    p.textures.alpha = fur::TextureSlot::fromFile("/abs/mask.png");
    p.textures.length = fur::TextureSlot::fromGenerator({"strands", 3, 64, {}, {}});
    const fur::Preset moved =
        fur::rebasePresetFiles(p, "/home/u/presets/x.json", "/home/u/other/deep/y.json");
    EXPECT_EQ(moved.textures.diffuse.file, "../../presets/tex/fur.png");
    EXPECT_EQ(fur::resolvePresetRelativePath(moved.textures.diffuse.file, "/home/u/other/deep/y.json"),
              "/home/u/presets/tex/fur.png");
    EXPECT_EQ(moved.textures.alpha, p.textures.alpha);
    EXPECT_EQ(moved.textures.length, p.textures.length);
    // Same folder: nothing changes.
    EXPECT_EQ(fur::rebasePresetFiles(p, "/home/u/presets/x.json", "/home/u/presets/z.json"), p);
}

TEST(PresetJson, TheMotionBlockIsOptionalRoundTripsAndChecksItsRanges)
{
    const fur::Preset p = fur::parsePreset(leopardText(), "leopard.json");
    EXPECT_FALSE(p.motion.on());
    EXPECT_EQ(fur::presetToJson(p).find("motion"), std::string::npos);
    fur::Preset moving = p;
    moving.motion = {0.04, 6.5};
    const std::string text = fur::presetToJson(moving);
    EXPECT_NE(text.find("\"motion\""), std::string::npos);
    EXPECT_EQ(fur::parsePreset(text, "moving.json"), moving);
    EXPECT_THAT(errorOf(withValue("/motion", {{"strength", 20.0}, {"maxBend", 1.0}})),
                AllOf(HasSubstr("/motion/strength"), HasSubstr("10")));
    EXPECT_THAT(errorOf(withValue("/motion", {{"strength", 0.1}})), HasSubstr("maxBend"));
    EXPECT_THAT(errorOf(withValue("/motion", {{"strength", 0.1}, {"maxBend", 1.0}, {"spring", 2}})),
                HasSubstr("spring"));
}

TEST(PresetJson, TheDrawnShellCountIsWrittenOnlyWhenSet)
{
    const fur::Preset p = fur::parsePreset(leopardText(), "leopard.json");
    EXPECT_EQ(p.shells.count, 0);
    EXPECT_EQ(fur::presetToJson(p), leopardText());
    fur::Preset finer = p;
    finer.shells.count = 75;
    const std::string text = fur::presetToJson(finer);
    EXPECT_NE(text.find("\"count\": 75"), std::string::npos);
    EXPECT_EQ(fur::parsePreset(text, "finer.json"), finer);
    EXPECT_THAT(errorOf(withValue("/shells/count", 300)),
                AllOf(HasSubstr("/shells/count"), HasSubstr("256")));
}

TEST(PresetJson, CullingBackFacingShellsIsWrittenOnlyWhenOn)
{
    const fur::Preset p = fur::parsePreset(leopardText(), "leopard.json");
    EXPECT_FALSE(p.shells.cullBackFaces);
    fur::Preset culled = p;
    culled.shells.cullBackFaces = true;
    const std::string text = fur::presetToJson(culled);
    EXPECT_NE(text.find("\"cullBackFaces\": true"), std::string::npos);
    EXPECT_EQ(fur::parsePreset(text, "culled.json"), culled);
    EXPECT_THAT(errorOf(withValue("/shells/cullBackFaces", 1)), HasSubstr("/shells/cullBackFaces"));
}

TEST(PresetJson, ThePrefilteredShellsSettingsAreWrittenOnlyWhenChanged)
{
    const fur::Preset p = fur::parsePreset(leopardText(), "leopard.json");
    EXPECT_EQ(p.lod.prefilterDepth, 4.5);
    EXPECT_EQ(p.lod.prefilterParallax, 1.5);
    EXPECT_EQ(fur::presetToJson(p).find("prefilter"), std::string::npos);
    fur::Preset changed = p;
    changed.lod.prefilterDepth = 0.0;
    changed.lod.prefilterParallax = 2.25;
    const std::string text = fur::presetToJson(changed);
    EXPECT_NE(text.find("\"prefilterDepth\": 0"), std::string::npos);
    EXPECT_EQ(fur::parsePreset(text, "changed.json"), changed);
    EXPECT_THAT(errorOf(withValue("/lod/prefilterParallax", -1.0)), HasSubstr("/lod/prefilterParallax"));
    EXPECT_THAT(errorOf(withValue("/lod/prefilterDepth", 5000.0)), HasSubstr("/lod/prefilterDepth"));
}

TEST(PresetJson, TheDiffuseSlotCanTakeTheMeshsOwnColourAndOnlyIt)
{
    const nlohmann::json mesh = {{"source", "mesh"}};
    const fur::Preset p = fur::parsePreset(withValue("/textures/diffuse", mesh), "mesh.json");
    EXPECT_EQ(p.textures.diffuse, fur::TextureSlot::fromMesh());
    const std::string text = fur::presetToJson(p);
    EXPECT_NE(text.find("\"source\": \"mesh\""), std::string::npos);
    EXPECT_EQ(fur::parsePreset(text, "again.json"), p);
    // The slot's own image is empty: the renderer takes the mesh's colours.
    EXPECT_TRUE(fur::loadSlot(p.textures.diffuse, fur::TextureUse::Diffuse, "", "/textures/diffuse").empty());
    EXPECT_THAT(errorOf(withValue("/textures/alpha", mesh)),
                AllOf(HasSubstr("/textures/alpha/source"), HasSubstr("only the diffuse slot")));
    EXPECT_THAT(errorOf(withValue("/textures/diffuse", {{"source", "vertex"}})),
                AllOf(HasSubstr("/textures/diffuse/source"), HasSubstr("\"mesh\"")));
    EXPECT_THAT(errorOf(withValue("/textures/diffuse", {{"source", "mesh"}, {"file", "a.png"}})),
                HasSubstr("/textures/diffuse"));
}

TEST(PresetJson, TheDiffusesColourSpaceIsWrittenOnlyWhenLinearAndOnlyTheDiffuseHasOne)
{
    // The default, sRGB, is not written: files from before read and write alike.
    const std::string plain = fur::builtinPresets().front().json;
    EXPECT_EQ(plain.find("colourSpace"), std::string::npos);
    const nlohmann::json linearFile = {{"file", "fur.exr"}, {"channel", "auto"}, {"colourSpace", "linear"}};
    const fur::Preset p = fur::parsePreset(withValue("/textures/diffuse", linearFile), "linear.json");
    EXPECT_EQ(p.textures.diffuse.colourSpace, fur::ColourSpace::Linear);
    EXPECT_EQ(p.textures.diffuse.file, "fur.exr");
    const std::string text = fur::presetToJson(p);
    EXPECT_NE(text.find("\"colourSpace\": \"linear\""), std::string::npos);
    EXPECT_EQ(fur::parsePreset(text, "again.json"), p);
    const nlohmann::json generated = {
        {"generator", "leopard"}, {"seed", 3}, {"size", 64}, {"colourSpace", "linear"}};
    EXPECT_EQ(
        fur::parsePreset(withValue("/textures/diffuse", generated), "g.json").textures.diffuse.colourSpace,
        fur::ColourSpace::Linear);
    // Saying sRGB is allowed and reads as the default.
    const nlohmann::json srgb = {{"file", "fur.png"}, {"colourSpace", "srgb"}};
    EXPECT_EQ(fur::parsePreset(withValue("/textures/diffuse", srgb), "s.json").textures.diffuse,
              fur::TextureSlot::fromFile("fur.png"));
    // Data slots are never decoded; an unknown space is named.
    EXPECT_THAT(errorOf(withValue("/textures/alpha", linearFile)),
                AllOf(HasSubstr("/textures/alpha/colourSpace"), HasSubstr("data slot")));
    EXPECT_THAT(errorOf(withValue("/textures/diffuse", {{"file", "a.png"}, {"colourSpace", "adobe"}})),
                AllOf(HasSubstr("/textures/diffuse/colourSpace"), HasSubstr("srgb")));
}

TEST(PresetJson, TheLengthMapSpaceIsWrittenOnlyWhenItIsTheMesh)
{
    fur::Preset p = fur::defaultPreset();
    EXPECT_THAT(fur::presetToJson(p), testing::Not(HasSubstr("mapSpace")));
    p.length.mapSpace = fur::LengthMapSpace::Mesh;
    EXPECT_THAT(fur::presetToJson(p), HasSubstr("\"mapSpace\": \"mesh\""));
    EXPECT_THAT(errorOf(withValue("/length/mapSpace", "uv")),
                AllOf(HasSubstr("/length/mapSpace"), HasSubstr("tiled"), HasSubstr("mesh")));
}
