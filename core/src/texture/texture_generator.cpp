#include <fur/base/error.hpp>
#include <fur/texture/texture_generator.hpp>

#include "texture/generators.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fur {

namespace {

const std::vector<GeneratorEntry>& entries()
{
    static const std::vector<GeneratorEntry> all = [] {
        std::vector<GeneratorEntry> list = patternGeneratorEntries();
        for (GeneratorEntry& entry : maskGeneratorEntries())
            list.push_back(std::move(entry));
        for (GeneratorEntry& entry : directionGeneratorEntries())
            list.push_back(std::move(entry));
        return list;
    }();
    return all;
}

const GeneratorEntry* findEntry(std::string_view name)
{
    for (const GeneratorEntry& entry : entries())
        if (entry.info.name == name)
            return &entry;
    return nullptr;
}

// Shortest text that reads back as the same double: "0.01", not "0.010000".
std::string formatNumber(double value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string rangeText(const GeneratorParam& param)
{
    return "[" + formatNumber(param.minValue) + ", " + formatNumber(param.maxValue) + "]";
}

bool inRange(double value, const GeneratorParam& param)
{
    // Written so that NaN is out of range.
    return value >= param.minValue && value <= param.maxValue;
}

std::string parameterList(const GeneratorInfo& info)
{
    std::string list;
    for (const GeneratorParam& param : info.params)
        list += (list.empty() ? "" : ", ") + param.name;
    return list;
}

const GeneratorParam* findParam(const GeneratorInfo& info, std::string_view name)
{
    for (const GeneratorParam& param : info.params)
        if (param.name == name)
            return &param;
    return nullptr;
}

[[noreturn]] void reject(const GeneratorSpec& spec, const std::string& reason)
{
    throw Error::at("generator '" + spec.name + "'", "", reason);
}

const GeneratorParam& checkedParam(const GeneratorSpec& spec, const GeneratorInfo& info,
                                   const std::string& name, GeneratorParam::Kind kind)
{
    const GeneratorParam* param = findParam(info, name);
    if (!param)
        reject(spec, "unknown parameter '" + name + "' (parameters: " + parameterList(info) + ")");
    if (param->kind != kind)
        reject(spec, "parameter '" + name + "' is a " +
                         (param->kind == GeneratorParam::Kind::Colour ? "colour, not a number"
                                                                      : "number, not a colour"));
    return *param;
}

} // namespace

GeneratorParam numberParam(std::string name, double defaultValue, double minValue, double maxValue,
                           std::string description)
{
    GeneratorParam param;
    param.name = std::move(name);
    param.kind = GeneratorParam::Kind::Number;
    param.defaultValue = defaultValue;
    param.minValue = minValue;
    param.maxValue = maxValue;
    param.description = std::move(description);
    return param;
}

GeneratorParam colourParam(std::string name, std::array<double, 3> defaultColour, std::string description)
{
    GeneratorParam param;
    param.name = std::move(name);
    param.kind = GeneratorParam::Kind::Colour;
    param.defaultColour = defaultColour;
    param.minValue = 0.0;
    param.maxValue = 1.0; // a texture stores [0,1]; brightening is the colour ramp's job
    param.description = std::move(description);
    return param;
}

const GeneratorParam& GeneratorInput::param(std::string_view name, GeneratorParam::Kind kind) const
{
    const GeneratorParam* found = findParam(m_info, name);
    if (!found || found->kind != kind)
        throw std::logic_error("generator '" + m_info.name + "' reads undeclared parameter '" +
                               std::string(name) + "'");
    return *found;
}

float GeneratorInput::number(std::string_view name) const
{
    const GeneratorParam& declared = param(name, GeneratorParam::Kind::Number);
    const auto it = m_spec.numbers.find(declared.name);
    return float(it != m_spec.numbers.end() ? it->second : declared.defaultValue);
}

int GeneratorInput::count(std::string_view name) const
{
    return std::max(1, int(std::lround(number(name))));
}

std::array<float, 3> GeneratorInput::colour(std::string_view name) const
{
    const GeneratorParam& declared = param(name, GeneratorParam::Kind::Colour);
    const auto it = m_spec.colours.find(declared.name);
    const std::array<double, 3>& value = it != m_spec.colours.end() ? it->second : declared.defaultColour;
    return {float(value[0]), float(value[1]), float(value[2])};
}

const std::vector<GeneratorInfo>& textureGenerators()
{
    static const std::vector<GeneratorInfo> infos = [] {
        std::vector<GeneratorInfo> list;
        for (const GeneratorEntry& entry : entries())
            list.push_back(entry.info);
        return list;
    }();
    return infos;
}

const GeneratorInfo* findGenerator(std::string_view name)
{
    for (const GeneratorInfo& info : textureGenerators())
        if (info.name == name)
            return &info;
    return nullptr;
}

void validateGeneratorSpec(const GeneratorSpec& spec)
{
    const GeneratorInfo* info = findGenerator(spec.name);
    if (!info) {
        std::string known;
        for (const GeneratorInfo& candidate : textureGenerators())
            known += (known.empty() ? "" : ", ") + candidate.name;
        reject(spec, "unknown generator (known: " + known + ")");
    }
    if (spec.size < kMinGeneratedSize || spec.size > kMaxGeneratedSize)
        reject(spec, "size " + std::to_string(spec.size) + " is outside [" +
                         std::to_string(kMinGeneratedSize) + ", " + std::to_string(kMaxGeneratedSize) + "]");

    for (const auto& [name, value] : spec.numbers) {
        const GeneratorParam& param = checkedParam(spec, *info, name, GeneratorParam::Kind::Number);
        if (!inRange(value, param))
            reject(spec,
                   "parameter '" + name + "' = " + formatNumber(value) + " is outside " + rangeText(param));
    }
    static constexpr const char* kChannelNames[3] = {"red", "green", "blue"};
    for (const auto& [name, value] : spec.colours) {
        const GeneratorParam& param = checkedParam(spec, *info, name, GeneratorParam::Kind::Colour);
        for (int c = 0; c < 3; ++c)
            if (!inRange(value[c], param))
                reject(spec, "parameter '" + name + "' " + kChannelNames[c] + " = " + formatNumber(value[c]) +
                                 " is outside " + rangeText(param));
    }
}

Image generateTexture(const GeneratorSpec& spec)
{
    validateGeneratorSpec(spec);
    const GeneratorEntry* entry = findEntry(spec.name);
    Image image = entry->generate(GeneratorInput(spec, entry->info));
    // Generators work in float; the contract is 8-bit-exact values.
    quantizeTo8Bit(image);
    return image;
}

} // namespace fur
