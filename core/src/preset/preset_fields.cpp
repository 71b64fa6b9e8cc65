#include "base/json_reader.hpp"
#include "preset/field_names.hpp"

#include <fur/base/error.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/preset/preset_io.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

namespace fur {

using field_names::kChannels;

namespace {

std::string componentPath(const PresetField& field, int component)
{
    return std::string(field.path) + "/" + std::to_string(component);
}

void rangeProblem(std::vector<PresetProblem>& out, std::string path, double v, Range range)
{
    if (!std::isfinite(v))
        out.push_back({std::move(path), json::formatNumber(v) + " is not a finite number"});
    else if (v < range.min || v > range.max)
        out.push_back({std::move(path),
                       json::formatNumber(v) + " is outside the allowed range " + json::formatRange(range)});
}

void slotProblems(std::vector<PresetProblem>& out, const PresetField& field, const TextureSlot& slot)
{
    const std::string path(field.path);
    if (slot.colourSpace != ColourSpace::Srgb && slot.colourSpace != ColourSpace::Linear)
        out.push_back({path + "/colourSpace",
                       "colour space " + std::to_string(int(slot.colourSpace)) + " is not one of 2"});
    else if (slot.colourSpace != ColourSpace::Srgb &&
             (!field.colourSpaceAllowed || slot.kind == TextureSlot::Kind::Mesh ||
              slot.kind == TextureSlot::Kind::None))
        out.push_back(
            {path + "/colourSpace",
             field.colourSpaceAllowed
                 ? "only a file's or a generator's colours have a colour space (a mesh's follow glTF)"
                 : "a data slot (mask, length, direction) is never decoded: only the diffuse has a "
                   "colour space"});
    switch (slot.kind) {
    case TextureSlot::Kind::None:
        return;
    case TextureSlot::Kind::Mesh:
        if (!field.meshSourceAllowed)
            out.push_back({path + "/source", "\"mesh\" colours fur: only the diffuse slot can take it"});
        return;
    case TextureSlot::Kind::File:
        if (slot.file.empty())
            out.push_back({path + "/file", "the file path is empty"});
        if (int(slot.channel) < 0 || int(slot.channel) >= int(kChannels.size()))
            out.push_back({path + "/channel", "channel " + std::to_string(int(slot.channel)) +
                                                  " is not one of " + std::to_string(kChannels.size())});
        else if (slot.channel == MaskChannel::Strand && !field.strandChannelAllowed)
            out.push_back({path + "/channel", "\"strand\" is the alpha slot's: a length map is one channel"});
        return;
    case TextureSlot::Kind::Generator:
        try {
            validateGeneratorSpec(slot.generator);
        } catch (const Error& e) {
            out.push_back({path, e.what()});
        }
        return;
    }
    out.push_back({path, "unknown slot kind " + std::to_string(int(slot.kind))});
}

void fieldProblems(std::vector<PresetProblem>& out, const PresetField& field, const Preset& p)
{
    const std::string path(field.path);
    switch (field.type) {
    case FieldType::Text:
    case FieldType::Bool:
        return;
    case FieldType::Integer:
    case FieldType::Number:
        rangeProblem(out, path, field.get(p, 0), field.range);
        return;
    case FieldType::Choice: {
        const double v = field.get(p, 0);
        if (!(v >= 0.0 && v < double(field.choices.size())))
            out.push_back({path, "choice " + json::formatNumber(v) + " is not one of the " +
                                     std::to_string(field.choices.size()) + " allowed"});
        return;
    }
    case FieldType::Vector:
    case FieldType::Colour:
        for (int c = 0; c < field.components; ++c)
            rangeProblem(out, componentPath(field, c), field.get(p, c), field.range);
        return;
    case FieldType::Stops: {
        const std::size_t count = p.ramp.stops.size();
        if (count < 1 || count > std::size_t(kMaxRampStops)) {
            out.push_back(
                {path, std::to_string(count) + " stops; a ramp has 1 to " + std::to_string(kMaxRampStops)});
            return;
        }
        for (std::size_t i = 0; i < count; ++i) {
            const std::string stop = path + "/" + std::to_string(i);
            rangeProblem(out, stop + "/position", p.ramp.stops[i].position, {0.0, 1.0});
            for (int c = 0; c < 4; ++c)
                rangeProblem(out, stop + "/rgba/" + std::to_string(c), p.ramp.stops[i].rgba[c], field.range);
        }
        return;
    }
    case FieldType::Slot:
        slotProblems(out, field, p.textures.*field.slot);
        return;
    }
}

std::string typeName(const PresetField& f)
{
    switch (f.type) {
    case FieldType::Text:
        return "string";
    case FieldType::Bool:
        return "boolean";
    case FieldType::Integer:
        return "integer";
    case FieldType::Number:
        return "number";
    case FieldType::Choice:
        return "string";
    case FieldType::Vector:
        return f.components == 2 ? "[u, v]" : (f.nullIsMeshDown ? "[x, y, z] or null" : "[x, y, z]");
    case FieldType::Colour:
        return "[r, g, b]";
    case FieldType::Stops:
        return "array of stops";
    case FieldType::Slot:
        return "slot";
    }
    return "?";
}

std::string rangeText(const PresetField& f)
{
    switch (f.type) {
    case FieldType::Text:
    case FieldType::Bool:
    case FieldType::Slot:
        return "";
    case FieldType::Integer:
        return std::to_string(int(f.range.min)) + " – " + std::to_string(int(f.range.max));
    case FieldType::Choice: {
        std::string names;
        for (std::string_view c : f.choices)
            names += (names.empty() ? "`" : ", `") + std::string(c) + "`";
        return names;
    }
    case FieldType::Stops:
        return "1 – " + std::to_string(kMaxRampStops) + " stops, each value " +
               json::formatNumber(f.range.min) + " – " + json::formatNumber(f.range.max);
    case FieldType::Number:
    case FieldType::Vector:
    case FieldType::Colour:
        return json::formatNumber(f.range.min) + " – " + json::formatNumber(f.range.max);
    }
    return "";
}

std::string defaultText(const PresetField& f)
{
    const Preset d;
    switch (f.type) {
    case FieldType::Text:
        return "`\"" + d.name + "\"`";
    case FieldType::Bool:
        return f.get(d, 0) != 0.0 ? "`true`" : "`false`";
    case FieldType::Integer:
    case FieldType::Number:
        return "`" + json::formatNumber(f.get(d, 0)) + "`";
    case FieldType::Choice:
        return "`" + std::string(f.choices[std::size_t(f.get(d, 0))]) + "`";
    case FieldType::Vector:
    case FieldType::Colour: {
        if (f.nullIsMeshDown)
            return "`null`";
        std::string v;
        for (int c = 0; c < f.components; ++c)
            v += (c ? ", " : "[") + json::formatNumber(f.get(d, c));
        return "`" + v + "]`";
    }
    case FieldType::Stops:
        return std::to_string(d.ramp.stops.size()) + " stops";
    case FieldType::Slot:
        return "`null`";
    }
    return "";
}

std::string presenceText(const PresetField& f)
{
    switch (f.presence) {
    case FieldPresence::Required:
        return "required";
    case FieldPresence::Optional:
        return "optional";
    case FieldPresence::WhenSet:
        return "optional, written when set";
    }
    return "";
}

// The rules across fields: a zero wind direction that blows, a length
// source with no length map.
std::vector<PresetProblem> presetRuleProblems(const Preset& p)
{
    std::vector<PresetProblem> out;
    if (p.wind.strength > 0.0 && p.wind.direction == glm::dvec3(0.0))
        out.push_back({"/wind/direction", "a zero direction with strength > 0 has no direction to blow in"});
    if (p.length.source == LengthSource::Texture && p.textures.length.kind == TextureSlot::Kind::None)
        out.push_back({"/length/source", "\"texture\" needs a texture in /textures/length"});
    if (p.textures.projection == TextureProjection::Triplanar && !p.textures.tilesBySize())
        out.push_back({"/textures/projection", "\"triplanar\" needs a tile size in /textures/tileSize"});
    return out;
}

} // namespace

bool pathIsUnder(std::string_view path, std::string_view prefix)
{
    return path.size() > prefix.size() + 1 && path.substr(0, prefix.size()) == prefix &&
           path[prefix.size()] == '/';
}

const PresetField* findPresetField(std::string_view path)
{
    for (const PresetField& f : presetFields())
        if (f.path == path)
            return &f;
    return nullptr;
}

const PresetBlock* presetBlockOf(std::string_view path)
{
    for (const PresetBlock& b : presetBlocks())
        if (path == b.path || pathIsUnder(path, b.path))
            return &b;
    return nullptr;
}

bool fieldIsDefault(const PresetField& field, const Preset& preset)
{
    static const Preset defaults;
    switch (field.type) {
    case FieldType::Text:
        return preset.name == defaults.name;
    case FieldType::Stops:
        return preset.ramp.stops == defaults.ramp.stops;
    case FieldType::Slot:
        return preset.textures.*field.slot == defaults.textures.*field.slot;
    default:
        for (int c = 0; c < field.components; ++c)
            if (field.get(preset, c) != field.get(defaults, c))
                return false;
        return true;
    }
}

bool fieldIsWritten(const PresetField& field, const Preset& preset)
{
    if (const PresetBlock* block = presetBlockOf(field.path)) {
        const bool anySet =
            std::any_of(presetFields().begin(), presetFields().end(), [&](const PresetField& f) {
                return presetBlockOf(f.path) == block && !fieldIsDefault(f, preset);
            });
        if (!anySet)
            return false;
    }
    return field.presence != FieldPresence::WhenSet || !fieldIsDefault(field, preset);
}

std::vector<PresetProblem> presetProblems(const Preset& preset)
{
    std::vector<PresetProblem> out;
    for (const PresetField& field : presetFields())
        fieldProblems(out, field, preset);
    for (PresetProblem& rule : presetRuleProblems(preset))
        out.push_back(std::move(rule));
    return out;
}

void validatePreset(const Preset& preset, std::string_view source)
{
    const std::vector<PresetProblem> problems = presetProblems(preset);
    if (!problems.empty())
        throw Error::at(source, problems.front().path, problems.front().reason);
}

std::string presetFieldsMarkdown()
{
    std::string md = "| path | type | presence | default | range / values | meaning |\n"
                     "|---|---|---|---|---|---|\n"
                     "| `/format` | string | required | | `\"" +
                     std::string(kPresetFormat) +
                     "\"` | the format's tag |\n"
                     "| `/version` | integer | required | | `" +
                     std::to_string(kPresetVersion) +
                     "` | a newer version is refused with a clear message |\n";
    const PresetBlock* block = nullptr;
    for (const PresetField& f : presetFields()) {
        const PresetBlock* b = presetBlockOf(f.path);
        if (b && b != block)
            md += "| `" + std::string(b->path) + "` | object | optional block | absent | | " +
                  std::string(b->meaning) + " |\n";
        block = b;
        std::string meaning(f.meaning);
        // A '|' inside a cell would end it.
        for (std::size_t at = 0; (at = meaning.find('|', at)) != std::string::npos; at += 2)
            meaning.replace(at, 1, "\\|");
        md += "| `" + std::string(f.path) + "` | " + typeName(f) + " | " + presenceText(f) + " | " +
              defaultText(f) + " | " + rangeText(f) + " | " + meaning + " |\n";
    }
    return md;
}

} // namespace fur
