// The JSON Schema of FURSTUDIO_shell_fur, its preset made from the preset
// field table (fur/preset/preset_fields.hpp), so that the schema, the
// reader, the writer and docs/preset-format.md cannot disagree.

#include "exchange/gltf_fur_fields.hpp"
#include "preset/field_names.hpp"

#include <fur/exchange/gltf_fur.hpp>
#include <fur/preset/colour_ramp.hpp>
#include <fur/preset/preset_fields.hpp>
#include <fur/preset/preset_io.hpp>

#include <nlohmann/json.hpp>

namespace fur {

namespace {

using nlohmann::json;

json names(std::span<const std::string_view> list)
{
    json out = json::array();
    for (const std::string_view n : list)
        out.push_back(std::string(n));
    return out;
}

json numbers(int count, const Range& range)
{
    return {{"type", "array"},
            {"items", {{"type", "number"}, {"minimum", range.min}, {"maximum", range.max}}},
            {"minItems", count},
            {"maxItems", count}};
}

json slotSchema(const PresetField& field)
{
    json texture = {{"type", "object"},
                    {"properties",
                     {{kFurSlotTexture, {{"$ref", "#/$defs/textureInfo"}}},
                      {"channel", {{"enum", names(field_names::kChannels)}}}}},
                    {"required", {kFurSlotTexture}},
                    {"additionalProperties", false}};
    if (field.colourSpaceAllowed)
        texture["properties"]["colourSpace"] = {{"enum", names(field_names::kColourSpaces)}};
    json choices = json::array({{{"type", "null"}}, texture});
    if (field.meshSourceAllowed)
        choices.push_back({{"type", "object"},
                           {"properties", {{"source", {{"const", "mesh"}}}}},
                           {"required", {"source"}},
                           {"additionalProperties", false}});
    return {{"oneOf", choices}};
}

json fieldSchema(const PresetField& field)
{
    json s;
    switch (field.type) {
    case FieldType::Text:
        s = {{"type", "string"}};
        break;
    case FieldType::Bool:
        s = {{"type", "boolean"}};
        break;
    case FieldType::Integer:
        s = {{"type", "integer"}, {"minimum", field.range.min}, {"maximum", field.range.max}};
        break;
    case FieldType::Number:
        s = {{"type", "number"}, {"minimum", field.range.min}, {"maximum", field.range.max}};
        break;
    case FieldType::Choice:
        s = {{"enum", names(field.choices)}};
        break;
    case FieldType::Vector:
    case FieldType::Colour:
        s = numbers(field.components, field.range);
        if (field.nullIsMeshDown)
            s = {{"oneOf", json::array({{{"type", "null"}}, s})}};
        break;
    case FieldType::Stops:
        s = {{"type", "array"},
             {"minItems", 1},
             {"maxItems", kMaxRampStops},
             {"items",
              {{"type", "object"},
               {"properties",
                {{"position", {{"type", "number"}, {"minimum", 0.0}, {"maximum", 1.0}}},
                 {"rgba", numbers(4, field.range)}}},
               {"required", {"position", "rgba"}},
               {"additionalProperties", false}}}};
        break;
    case FieldType::Slot:
        s = slotSchema(field);
        break;
    }
    s["description"] = std::string(field.meaning);
    return s;
}

json objectSchema()
{
    return {{"type", "object"}, {"properties", json::object()}, {"additionalProperties", false}};
}

// The preset object: the table's paths as nested objects.
json presetSchema()
{
    json preset = objectSchema();
    preset["description"] =
        "A Fur Studio preset (docs/preset-format.md), its texture slots naming glTF textures";
    preset["properties"]["format"] = {{"const", std::string(kPresetFormat)}};
    preset["properties"]["version"] = {{"const", kPresetVersion}};
    preset["required"] = {"format", "version"};
    for (const PresetField& field : presetFields()) {
        const std::string path(field.path);
        json* object = &preset;
        std::size_t at = 1;
        for (std::size_t slash; (slash = path.find('/', at)) != std::string::npos; at = slash + 1) {
            const std::string key = path.substr(at, slash - at);
            const std::string prefix = path.substr(0, slash);
            json& child = (*object)["properties"][key];
            if (child.is_null()) {
                child = objectSchema();
                for (const PresetBlock& block : presetBlocks())
                    if (block.path == prefix)
                        child["description"] = std::string(block.meaning);
                // An object is there whenever it holds a required field,
                // unless it is an optional block.
            }
            object = &child;
        }
        const std::string key = path.substr(at);
        (*object)["properties"][key] = fieldSchema(field);
        if (field.presence == FieldPresence::Required)
            (*object)["required"].push_back(key);
    }
    // Objects holding required fields are required where they stand, but
    // for the optional blocks.
    for (auto& [key, child] : preset["properties"].items()) {
        const bool block = presetBlockOf("/" + key + "/x") != nullptr;
        if (child.contains("required") && child.value("type", "") == "object" && !block)
            preset["required"].push_back(key);
    }
    return preset;
}

} // namespace

std::string furExtensionSchema()
{
    json schema = {
        {"$schema", "https://json-schema.org/draft/2020-12/schema"},
        {"$id", "FURSTUDIO_shell_fur.schema.json"},
        {"title", std::string(kFurExtensionName)},
        {"description", "Shell fur on a glTF material: the whole Fur Studio preset, the fur scale it was "
                        "authored at and, where it is not glTF's +Y, the up axis (docs/gltf-extension.md)."},
        {"type", "object"},
        {"properties",
         {{"preset", presetSchema()},
          {"furScale",
           {{"type", "number"},
            {"exclusiveMinimum", 0},
            {"description", "mesh units (glTF: metres, after the node transforms) per preset unit (1 cm)"}}},
          {"up",
           {{"type", "array"},
            {"items", {{"type", "number"}}},
            {"minItems", 3},
            {"maxItems", 3},
            {"description", "the unit axis the fur's stage, gravity and turntable take as up; absent: +Y"}}},
          {"extensions", {{"type", "object"}}},
          {"extras", true}}},
        {"required", {"preset", "furScale"}},
        {"additionalProperties", false},
        {"$defs",
         {{"textureInfo",
           {{"type", "object"},
            {"description", "a glTF textureInfo: the texture's index, read at TEXCOORD_0"},
            {"properties",
             {{"index", {{"type", "integer"}, {"minimum", 0}}},
              {"texCoord", {{"const", 0}}},
              {"extensions", {{"type", "object"}}},
              {"extras", true}}},
            {"required", {"index"}},
            {"additionalProperties", false}}}}}};
    return schema.dump(2) + "\n";
}

} // namespace fur
