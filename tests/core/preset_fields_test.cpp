// The preset field table (fur/preset/preset_fields.hpp) against the file
// format: each entry's path, range and presence are checked through the
// JSON text by pointer, not through the table's own accessors alone.
#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/preset/preset_io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

using testing::AllOf;
using testing::HasSubstr;

namespace {

using Json = nlohmann::ordered_json;

bool numeric(const fur::PresetField& f)
{
    using fur::FieldType;
    return f.type == FieldType::Bool || f.type == FieldType::Integer || f.type == FieldType::Number ||
           f.type == FieldType::Choice || f.type == FieldType::Vector || f.type == FieldType::Colour;
}

// An allowed value other than the default, for every component.
double otherValue(const fur::PresetField& f, double current)
{
    using fur::FieldType;
    switch (f.type) {
    case FieldType::Bool:
        return current != 0.0 ? 0.0 : 1.0;
    case FieldType::Choice:
        return std::fmod(current + 1.0, double(f.choices.size()));
    case FieldType::Integer:
        return current < f.range.max ? current + 1.0 : current - 1.0;
    default: {
        // A quarter of the way in (a tenth on wide ranges): never the default's bound.
        const double span = f.range.max - f.range.min;
        const double v = f.range.min + (span > 100.0 ? 0.1 : 0.25) * std::min(span, 1000.0);
        return v == current ? f.range.min + 0.5 * std::min(span, 1000.0) : v;
    }
    }
}

// The preset with one field set away from its default, and the rules across
// fields kept (a length texture for its source, a direction for a wind that blows).
fur::Preset withOtherValue(const fur::PresetField& f)
{
    fur::Preset p;
    if (f.type == fur::FieldType::Text) {
        p.name = "Changed";
    } else if (f.type == fur::FieldType::Stops) {
        p.ramp.stops = {
            {0.0, {0.1, 0.2, 0.3, 1.0}}, {0.4, {2.5, 1.0, 0.5, 0.7}}, {1.0, {1.0, 1.0, 1.0, 0.0}}};
    } else if (f.type == fur::FieldType::Slot) {
        p.textures.*f.slot = fur::TextureSlot::fromFile("changed.png");
    } else {
        for (int c = 0; c < f.components; ++c)
            f.set(p, c, otherValue(f, f.get(p, c)));
    }
    // The rules between fields (presetRuleProblems) kept.
    if (p.length.source == fur::LengthSource::Texture)
        p.textures.length = fur::TextureSlot::fromFile("length.png");
    if (p.textures.projection == fur::TextureProjection::Triplanar)
        p.textures.tileSize = 4.0;
    return p;
}

Json jsonAt(const std::string& text, std::string_view path)
{
    const Json doc = Json::parse(text);
    const Json::json_pointer pointer{std::string(path)};
    return doc.contains(pointer) ? doc.at(pointer) : Json();
}

// The message fur::Error carries out of `f`, or "" when it throws none.
template <class F> std::string errorFrom(F&& f)
{
    try {
        f();
    } catch (const fur::Error& e) {
        return e.what();
    }
    return {};
}

std::string validationError(const fur::Preset& p)
{
    return errorFrom([&] { fur::validatePreset(p, "memory"); });
}

std::string parseError(const std::string& text)
{
    return errorFrom([&] { fur::parsePreset(text, "test.json"); });
}

std::string leopardWith(std::string_view path, const Json& value)
{
    Json doc = Json::parse(fur::presetToJson(fur::defaultPreset()));
    doc[Json::json_pointer(std::string(path))] = value;
    return doc.dump(2);
}

const std::string kBegin =
    "<!-- preset-fields: begin (made by presetFieldsMarkdown(); see CONTRIBUTING.md) -->\n";
const std::string kEnd = "<!-- preset-fields: end -->";

} // namespace

TEST(PresetFields, PathsAndEditorKeysAreUniqueAndChoicesHaveTheirLabels)
{
    std::set<std::string_view> paths, keys;
    for (const fur::PresetField& f : fur::presetFields()) {
        SCOPED_TRACE(std::string(f.path));
        EXPECT_TRUE(paths.insert(f.path).second);
        EXPECT_TRUE(keys.insert(f.editor.key).second);
        EXPECT_FALSE(f.meaning.empty());
        EXPECT_FALSE(f.editor.group.empty());
        if (f.type == fur::FieldType::Choice) {
            EXPECT_GE(f.choices.size(), 2u);
            EXPECT_EQ(f.editor.choiceLabels.size(), f.choices.size());
        }
        if (numeric(f)) {
            EXPECT_NE(f.get, nullptr);
            EXPECT_NE(f.set, nullptr);
        }
        if (f.type == fur::FieldType::Slot) {
            EXPECT_NE(f.slot, nullptr);
        }
        EXPECT_LE(f.range.min, f.range.max);
    }
    for (const fur::PresetBlock& b : fur::presetBlocks())
        EXPECT_TRUE(std::any_of(fur::presetFields().begin(), fur::presetFields().end(),
                                [&](const fur::PresetField& f) { return fur::presetBlockOf(f.path) == &b; }))
            << b.path;
}

// Each entry moved off its default lands at its own path in the file (read
// back by JSON pointer from the text) and comes back equal.
TEST(PresetFields, EveryFieldIsWrittenAtItsPathAndReadBack)
{
    for (const fur::PresetField& f : fur::presetFields()) {
        SCOPED_TRACE(std::string(f.path));
        const fur::Preset p = withOtherValue(f);
        ASSERT_FALSE(p == fur::Preset{});
        const std::string text = fur::presetToJson(p);
        const Json at = jsonAt(text, f.path);
        ASSERT_FALSE(at.is_null() && f.type != fur::FieldType::Slot) << text;
        switch (f.type) {
        case fur::FieldType::Number:
        case fur::FieldType::Integer:
            EXPECT_EQ(at.get<double>(), f.get(p, 0));
            break;
        case fur::FieldType::Vector:
        case fur::FieldType::Colour:
            for (int c = 0; c < f.components; ++c)
                EXPECT_EQ(at.at(std::size_t(c)).get<double>(), f.get(p, c));
            break;
        case fur::FieldType::Bool:
            EXPECT_EQ(at.get<bool>(), f.get(p, 0) != 0.0);
            break;
        case fur::FieldType::Choice:
            EXPECT_EQ(at.get<std::string>(), f.choices[std::size_t(f.get(p, 0))]);
            break;
        case fur::FieldType::Slot:
            EXPECT_EQ(at.at("file").get<std::string>(), "changed.png");
            break;
        case fur::FieldType::Text:
            EXPECT_EQ(at.get<std::string>(), "Changed");
            break;
        case fur::FieldType::Stops:
            EXPECT_EQ(at.size(), 3u);
            break;
        }
        EXPECT_EQ(fur::parsePreset(text, "changed.json"), p);
    }
}

TEST(PresetFields, FieldsWrittenOnlyWhenSetAreAbsentAtTheirDefaults)
{
    const std::string text = fur::presetToJson(fur::Preset{});
    for (const fur::PresetField& f : fur::presetFields()) {
        SCOPED_TRACE(std::string(f.path));
        const bool inBlock = fur::presetBlockOf(f.path) != nullptr;
        const Json doc = Json::parse(text);
        const bool present = doc.contains(Json::json_pointer(std::string(f.path)));
        EXPECT_EQ(present, f.presence != fur::FieldPresence::WhenSet && !inBlock);
    }
}

// The validator refuses what the reader refuses, at the same path.
TEST(PresetFields, EveryOutOfRangeValueIsRefusedByTheReaderAndTheValidatorAtItsPath)
{
    for (const fur::PresetField& f : fur::presetFields()) {
        if (!numeric(f) || f.type == fur::FieldType::Bool)
            continue;
        SCOPED_TRACE(std::string(f.path));
        const double bad = f.type == fur::FieldType::Choice
                               ? double(f.choices.size())
                               : f.range.max + std::max(1.0, std::abs(f.range.max));
        fur::Preset p = withOtherValue(f); // the block is written
        f.set(p, 0, bad);
        const std::string place = f.components > 1 ? std::string(f.path) + "/0" : std::string(f.path);
        EXPECT_THAT(validationError(p), AllOf(HasSubstr("memory"), HasSubstr(place + ":")));
        Json value = f.type == fur::FieldType::Choice ? Json("no-such-choice") : Json(bad);
        const std::string pointer = place;
        Json doc = Json::parse(fur::presetToJson(withOtherValue(f)));
        doc[Json::json_pointer(pointer)] = value;
        EXPECT_THAT(parseError(doc.dump(2)), HasSubstr(place + ":"));
        if (f.type == fur::FieldType::Number || f.type == fur::FieldType::Vector ||
            f.type == fur::FieldType::Colour) {
            f.set(p, 0, std::numeric_limits<double>::quiet_NaN());
            EXPECT_THAT(validationError(p), AllOf(HasSubstr(place + ":"), HasSubstr("not a finite number")));
        }
    }
}

TEST(PresetFields, TheIssuesExamplesAreRefusedInMemory)
{
    fur::Preset p = fur::defaultPreset();
    p.textures.uvScale = {0.0, 1.0};
    EXPECT_THAT(validationError(p), AllOf(HasSubstr("/textures/uvScale/0"), HasSubstr("[0.001, 1000]")));
    p = fur::defaultPreset();
    p.strand.clumps = 0.0;
    EXPECT_THAT(validationError(p), AllOf(HasSubstr("/strand/clumps"), HasSubstr("[1, 128]")));
    p = fur::defaultPreset();
    p.ramp.stops.clear();
    EXPECT_THAT(validationError(p), HasSubstr("/colour/stops: 0 stops"));
    p = fur::defaultPreset();
    p.ramp.stops[1].rgba.g = 17.0;
    EXPECT_THAT(validationError(p), HasSubstr("/colour/stops/1/rgba/1:"));
}

TEST(PresetFields, SlotsAndTheRulesAcrossFieldsAreCheckedInMemoryAsInFiles)
{
    fur::Preset p = fur::defaultPreset();
    p.textures.alpha = fur::TextureSlot::fromMesh();
    EXPECT_THAT(validationError(p), HasSubstr("/textures/alpha/source: \"mesh\" colours fur"));
    p = fur::defaultPreset();
    p.textures.length = fur::TextureSlot::fromFile("l.png");
    p.textures.length.channel = fur::MaskChannel::Strand;
    EXPECT_THAT(validationError(p), HasSubstr("/textures/length/channel:"));
    EXPECT_THAT(parseError(leopardWith("/textures/length", {{"file", "l.png"}, {"channel", "strand"}})),
                HasSubstr("/textures/length/channel:"));
    p = fur::defaultPreset();
    p.textures.diffuse = fur::TextureSlot::fromFile("");
    EXPECT_THAT(validationError(p), HasSubstr("/textures/diffuse/file: the file path is empty"));
    p = fur::defaultPreset();
    p.textures.alpha.generator.size = 3;
    EXPECT_THAT(validationError(p), HasSubstr("/textures/alpha:"));
    p = fur::defaultPreset();
    p.length.source = fur::LengthSource::Texture;
    EXPECT_THAT(validationError(p), HasSubstr("/length/source: \"texture\" needs a texture"));
    EXPECT_THAT(parseError(leopardWith("/length/source", "texture")), HasSubstr("/length/source:"));
    p = fur::defaultPreset();
    p.textures.projection = fur::TextureProjection::Triplanar;
    EXPECT_THAT(validationError(p), HasSubstr("/textures/projection: \"triplanar\" needs a tile size"));
    EXPECT_THAT(parseError(leopardWith("/textures/projection", "triplanar")),
                HasSubstr("/textures/projection:"));
    p.textures.tileSize = 4.0;
    EXPECT_EQ(validationError(p), "");
    p = fur::defaultPreset();
    p.wind.strength = 1.0;
    p.wind.direction = glm::dvec3(0.0);
    EXPECT_THAT(validationError(p), HasSubstr("/wind/direction: a zero direction"));
}

TEST(PresetFields, EveryBuiltInPresetAndTheDefaultsAreValid)
{
    EXPECT_EQ(validationError(fur::Preset{}), "");
    for (const fur::BuiltinPreset& builtin : fur::builtinPresets()) {
        SCOPED_TRACE(builtin.id);
        EXPECT_EQ(validationError(fur::parsePreset(builtin.json, builtin.id)), "");
    }
}

// docs/preset-format.md's field table is made from the table; a change to
// either without the other fails here. FUR_UPDATE_DOCS=1 writes it anew.
TEST(PresetFields, TheDocsTableIsTheOneTheTableMakes)
{
    const std::string path = std::string(FUR_SOURCE_DIR) + "/docs/preset-format.md";
    std::string page = furtest::readFile(path);
    const std::size_t begin = page.find(kBegin);
    const std::size_t end = page.find(kEnd);
    ASSERT_NE(begin, std::string::npos) << path << " has no begin marker";
    ASSERT_NE(end, std::string::npos) << path << " has no end marker";
    const std::size_t from = begin + kBegin.size();
    const std::string made = fur::presetFieldsMarkdown();
    if (std::getenv("FUR_UPDATE_DOCS")) {
        page.replace(from, end - from, made);
        furtest::writeFile(path, page);
    }
    EXPECT_EQ(page.substr(from, end - from), made)
        << "regenerate with FUR_UPDATE_DOCS=1 fur_core_tests --gtest_filter='PresetFields.TheDocsTable*'";
}
