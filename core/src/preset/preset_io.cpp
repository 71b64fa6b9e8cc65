#include "base/json_reader.hpp"
#include "base/paths.hpp"
#include "base/text_file.hpp"
#include "preset/field_names.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/preset/preset_io.hpp>

#include <algorithm>
#include <array>
#include <filesystem>

namespace fur {

using Json = nlohmann::ordered_json; // keeps keys in the order a person reads a preset in
using json::Node;
using namespace field_names;

namespace {

// ---- reading -------------------------------------------------------------

GeneratorSpec readGenerator(const Node& n)
{
    GeneratorSpec spec;
    spec.name = n.child("generator").string();
    const GeneratorInfo* info = findGenerator(spec.name);
    if (!info) {
        std::string names;
        for (const GeneratorInfo& g : textureGenerators())
            names += (names.empty() ? "" : ", ") + g.name;
        n.child("generator").fail("unknown generator \"" + spec.name + "\" (known: " + names + ")");
    }
    spec.seed = n.child("seed").unsignedInteger();
    spec.size = n.child("size").integer(kMinGeneratedSize, kMaxGeneratedSize);
    if (n.has("params")) {
        const Node params = n.child("params");
        if (!params.value().is_object())
            params.fail("expected an object of generator parameters, got " + json::describe(params.value()));
        for (const auto& item : params.value().items()) {
            const Node p(item.value(), params.path() + "/" + item.key(), "");
            const auto it = std::find_if(info->params.begin(), info->params.end(),
                                         [&](const GeneratorParam& gp) { return gp.name == item.key(); });
            if (it == info->params.end()) {
                std::string names;
                for (const GeneratorParam& gp : info->params)
                    names += (names.empty() ? "" : ", ") + gp.name;
                params.child(item.key())
                    .fail("generator \"" + spec.name + "\" has no parameter '" + item.key() +
                          "' (parameters: " + names + ")");
            }
            const Range range{it->minValue, it->maxValue};
            if (it->kind == GeneratorParam::Kind::Number) {
                spec.numbers[item.key()] = params.child(item.key()).number(range);
            } else {
                const auto c = params.child(item.key()).numbers(3, range);
                spec.colours[item.key()] = {c[0], c[1], c[2]};
            }
        }
    }
    try {
        validateGeneratorSpec(spec);
    } catch (const Error& e) {
        n.fail(e.what());
    }
    return spec;
}

TextureSlot readSlot(const Node& n, const PresetField& field)
{
    if (n.isNull())
        return {};
    if (n.has("source")) {
        n.expectObject({"source"});
        const Node source = n.child("source");
        if (source.string() != "mesh")
            source.fail("expected \"mesh\" (the furred part's own base colour), got " +
                        json::describe(source.value()));
        return TextureSlot::fromMesh(); // only where the slot allows it: validatePreset's rule
    }
    // An empty path, a channel or a colour space the slot refuses:
    // validatePreset's rules.
    const auto readColourSpace = [&](TextureSlot& slot) {
        if (n.has("colourSpace"))
            slot.colourSpace = static_cast<ColourSpace>(n.child("colourSpace").choice(kColourSpaces));
    };
    if (n.has("file")) {
        n.expectObject({"file", "channel", "colourSpace"});
        TextureSlot slot = TextureSlot::fromFile(n.child("file").string());
        if (n.has("channel"))
            slot.channel = static_cast<MaskChannel>(n.child("channel").choice(kChannels));
        readColourSpace(slot);
        return slot;
    }
    if (n.has("generator")) {
        n.expectObject({"generator", "seed", "size", "params", "colourSpace"});
        TextureSlot slot = TextureSlot::fromGenerator(readGenerator(n));
        readColourSpace(slot);
        return slot;
    }
    n.fail(std::string("expected null, {\"file\": ...}") +
           (field.meshSourceAllowed ? ", {\"generator\": ...} or {\"source\": \"mesh\"}"
                                    : " or {\"generator\": ...}") +
           ", got " + json::describe(n.value()));
}

void readStops(const Node& stops, const PresetField& field, ColourRamp& ramp)
{
    const std::size_t count = stops.arraySize();
    if (count < 1 || count > std::size_t(kMaxRampStops))
        stops.fail(std::to_string(count) + " stops; a ramp has 1 to " + std::to_string(kMaxRampStops));
    ramp.stops.clear();
    for (std::size_t i = 0; i < count; ++i) {
        const Node s = stops.element(i);
        s.expectObject({"position", "rgba"});
        const auto c = s.child("rgba").numbers(4, field.range);
        ramp.stops.push_back({s.child("position").number({0.0, 1.0}), {c[0], c[1], c[2], c[3]}});
    }
}

void readField(const Node& n, const PresetField& field, Preset& p)
{
    switch (field.type) {
    case FieldType::Text:
        p.name = n.string();
        return;
    case FieldType::Bool:
        field.set(p, 0, n.boolean() ? 1.0 : 0.0);
        return;
    case FieldType::Integer:
        field.set(p, 0, n.integer(int(field.range.min), int(field.range.max)));
        return;
    case FieldType::Number:
        field.set(p, 0, n.number(field.range));
        return;
    case FieldType::Choice:
        field.set(p, 0, double(n.choice(field.choices)));
        return;
    case FieldType::Vector:
    case FieldType::Colour: {
        if (field.nullIsMeshDown && n.isNull()) {
            for (int c = 0; c < field.components; ++c)
                field.set(p, c, 0.0);
            return;
        }
        const auto v = n.numbers(std::size_t(field.components), field.range);
        if (field.nullIsMeshDown && std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; }))
            n.fail("a direction needs a length: use null for the mesh's down");
        for (int c = 0; c < field.components; ++c)
            field.set(p, c, v[std::size_t(c)]);
        return;
    }
    case FieldType::Stops:
        readStops(n, field, p.ramp);
        return;
    case FieldType::Slot:
        p.textures.*field.slot = readSlot(n, field);
        return;
    }
}

// The keys directly under `prefix` ("" for the root, "/shading", ...), in
// the table's order.
std::vector<std::string_view> childKeys(std::string_view prefix)
{
    std::vector<std::string_view> keys;
    for (const PresetField& f : presetFields()) {
        if (!pathIsUnder(f.path, prefix))
            continue;
        std::string_view rest = f.path.substr(prefix.size() + 1);
        rest = rest.substr(0, rest.find('/'));
        if (std::find(keys.begin(), keys.end(), rest) == keys.end())
            keys.push_back(rest);
    }
    return keys;
}

// An object that is not an optional block must be there when a field under
// it is required.
bool objectRequired(std::string_view path)
{
    for (const PresetBlock& b : presetBlocks())
        if (b.path == path)
            return false;
    for (const PresetField& f : presetFields())
        if (f.presence == FieldPresence::Required && pathIsUnder(f.path, path))
            return true;
    return false;
}

// A block holding its key alone, read as a value its rule allows
// ({"model": "unlit"}): the rest of the block stays at its defaults.
bool readAlone(const Node& n, const std::string& path, Preset& p)
{
    for (const PresetBlock& b : presetBlocks()) {
        if (b.path != path || b.aloneKey.empty() || !n.value().is_object() || n.value().size() != 1 ||
            !n.has(b.aloneKey))
            continue;
        Preset alone = p;
        readField(n.child(b.aloneKey), *findPresetField(path + "/" + std::string(b.aloneKey)), alone);
        if (b.alone(alone)) {
            p = std::move(alone);
            return true;
        }
    }
    return false;
}

// Reads the object at `prefix` ("" for the root): its keys are those the
// table has under it (and `extraKeys`, read by the caller).
void readObject(const Node& n, const std::string& prefix, Preset& p,
                std::initializer_list<std::string_view> extraKeys = {})
{
    const std::vector<std::string_view> keys = childKeys(prefix);
    std::vector<std::string_view> allowed(extraKeys);
    allowed.insert(allowed.end(), keys.begin(), keys.end());
    n.expectObject(allowed);
    for (std::string_view key : keys) {
        const std::string path = prefix + "/" + std::string(key);
        const PresetField* field = findPresetField(path);
        if (!n.has(key)) {
            if (field ? field->presence == FieldPresence::Required : objectRequired(path))
                n.child(key); // throws: missing required key
            continue;
        }
        const Node child = n.child(key);
        if (field)
            readField(child, *field, p);
        else if (!readAlone(child, path, p))
            readObject(child, path, p);
    }
}

Preset readPreset(const Node& root)
{
    const std::vector<std::string_view> keys = childKeys("");
    std::vector<std::string_view> allowed{"format", "version"};
    allowed.insert(allowed.end(), keys.begin(), keys.end());
    root.expectObject(allowed);
    if (root.child("format").string() != kPresetFormat)
        root.child("format").fail("expected \"" + std::string(kPresetFormat) + "\", got " +
                                  json::describe(root.child("format").value()));
    const Node version = root.child("version");
    if (!version.value().is_number_integer())
        version.fail("expected an integer version, got " + json::describe(version.value()));
    if (version.value().get<long long>() != kPresetVersion)
        version.fail("version " + version.value().dump() + " is not supported (this build reads version " +
                     std::to_string(kPresetVersion) + "; a newer Fur Studio may read it)");

    Preset p;
    readObject(root, "", p, {"format", "version"});
    // The slots' rules and those across fields, by the validator's code:
    // what a file may not say, a preset in memory may not either.
    if (const std::vector<PresetProblem> problems = presetProblems(p); !problems.empty())
        Node(root.value(), problems.front().path, root.source()).fail(problems.front().reason);
    return p;
}

// ---- writing -------------------------------------------------------------

// The slot's colour space, written only when it is not the default sRGB.
Json withColourSpace(Json slot, const TextureSlot& from)
{
    if (from.colourSpace != ColourSpace::Srgb)
        slot["colourSpace"] = kColourSpaces.at(std::size_t(from.colourSpace));
    return slot;
}

Json writeSlot(const TextureSlot& slot)
{
    switch (slot.kind) {
    case TextureSlot::Kind::None:
        return nullptr;
    case TextureSlot::Kind::Mesh:
        return {{"source", "mesh"}};
    case TextureSlot::Kind::File:
        return withColourSpace({{"file", slot.file}, {"channel", kChannels.at(std::size_t(slot.channel))}},
                               slot);
    case TextureSlot::Kind::Generator: {
        Json params = Json::object();
        for (const auto& [k, v] : slot.generator.numbers)
            params[k] = v;
        for (const auto& [k, c] : slot.generator.colours)
            params[k] = {c[0], c[1], c[2]};
        return withColourSpace({{"generator", slot.generator.name},
                                {"seed", slot.generator.seed},
                                {"size", slot.generator.size},
                                {"params", params}},
                               slot);
    }
    }
    return nullptr;
}

Json writeField(const PresetField& field, const Preset& p)
{
    switch (field.type) {
    case FieldType::Text:
        return p.name;
    case FieldType::Bool:
        return field.get(p, 0) != 0.0;
    case FieldType::Integer:
        return static_cast<long long>(field.get(p, 0));
    case FieldType::Number:
        return field.get(p, 0);
    case FieldType::Choice:
        return field.choices[std::size_t(field.get(p, 0))];
    case FieldType::Vector:
    case FieldType::Colour: {
        Json v = Json::array();
        bool zero = true;
        for (int c = 0; c < field.components; ++c) {
            v.push_back(field.get(p, c));
            zero = zero && field.get(p, c) == 0.0;
        }
        return field.nullIsMeshDown && zero ? Json(nullptr) : v;
    }
    case FieldType::Stops: {
        Json stops = Json::array();
        for (const ColourStop& s : p.ramp.stops)
            stops.push_back({{"position", s.position}, {"rgba", {s.rgba.r, s.rgba.g, s.rgba.b, s.rgba.a}}});
        return stops;
    }
    case FieldType::Slot:
        return writeSlot(p.textures.*field.slot);
    }
    return nullptr;
}

Json writePreset(const Preset& p)
{
    Json out = {{"format", kPresetFormat}, {"version", kPresetVersion}};
    for (const PresetField& field : presetFields())
        if (fieldIsWritten(field, p))
            out[Json::json_pointer(std::string(field.path))] = writeField(field, p);
    return out;
}

} // namespace

Preset parsePreset(std::string_view jsonText, std::string_view source)
{
    const nlohmann::json doc = json::parse(jsonText, source);
    return readPreset(Node(doc, "", source));
}

std::string presetToJson(const Preset& preset)
{
    return writePreset(preset).dump(2) + "\n";
}

Preset loadPresetFile(const std::string& path)
{
    return parsePreset(readTextFile(path, "preset file"), path);
}

std::string resolvePresetRelativePath(const std::string& file, const std::string& presetPath)
{
    return resolveRelativeTo(file, std::filesystem::path(presetPath).parent_path().string());
}

std::string makePresetRelativePath(const std::string& absoluteFile, const std::string& presetPath)
{
    const std::filesystem::path base = std::filesystem::absolute(presetPath).parent_path();
    const std::filesystem::path rel = std::filesystem::absolute(absoluteFile).lexically_relative(base);
    return rel.empty() ? absoluteFile : rel.generic_string();
}

Preset rebasePresetFiles(Preset preset, const std::string& fromPresetPath, const std::string& toPresetPath)
{
    for (TextureSlot* slot : {&preset.textures.diffuse, &preset.textures.alpha, &preset.textures.length,
                              &preset.textures.direction}) {
        if (slot->kind != TextureSlot::Kind::File || std::filesystem::path(slot->file).is_absolute())
            continue;
        slot->file =
            makePresetRelativePath(resolvePresetRelativePath(slot->file, fromPresetPath), toPresetPath);
    }
    return preset;
}

} // namespace fur

namespace fur {

void savePresetFile(const Preset& preset, const std::string& path)
{
    writeFileAtomically(path, presetToJson(preset));
}

} // namespace fur
