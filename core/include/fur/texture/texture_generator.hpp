#pragma once
// Deterministic, tileable procedural textures: the built-in presets' diffuse
// patterns and strand masks, so no binary asset ships with the project.

#include <fur/image/image.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace fur {

// What a slot's image feeds: RGBA colour, a one-channel mask (strands,
// length), or a two-channel (red, green) direction map.
// Mask: one channel (a length map). Strand: the alpha slot's strand mask,
// its red the profile and up to two more channels kept (docs/strand-shape.md).
enum class TextureUse { Diffuse, Mask, Direction, Strand };

struct GeneratorParam {
    enum class Kind { Number, Colour };
    std::string name;
    Kind kind = Kind::Number;
    double defaultValue = 0.0;                    // Number
    double minValue = 0.0;                        // Number (and each Colour channel)
    double maxValue = 1.0;                        // Number (and each Colour channel)
    std::array<double, 3> defaultColour{0, 0, 0}; // Colour, linear RGB
    std::string description;
};

struct GeneratorInfo {
    std::string name;
    TextureUse use = TextureUse::Diffuse;
    std::string description;
    std::vector<GeneratorParam> params;
};

// What a preset's texture slot says: generator name, seed, size and the
// parameters that differ from the defaults.
struct GeneratorSpec {
    std::string name;
    std::uint64_t seed = 1;
    int size = 256;
    std::map<std::string, double> numbers;
    std::map<std::string, std::array<double, 3>> colours;

    bool operator==(const GeneratorSpec&) const = default;
};

constexpr int kMinGeneratedSize = 4;
constexpr int kMaxGeneratedSize = 4096;

// Every generator, in a stable order.
const std::vector<GeneratorInfo>& textureGenerators();
// nullptr when there is no generator of that name.
const GeneratorInfo* findGenerator(std::string_view name);

// Throws fur::Error (naming the generator and parameter) for an unknown
// generator, an unknown parameter, a value out of range or a size outside
// [kMinGeneratedSize, kMaxGeneratedSize].
void validateGeneratorSpec(const GeneratorSpec& spec);

// The same spec always gives the same bytes. Diffuse generators return
// 4-channel RGBA (alpha 1), masks return 1 channel, direction maps 2 (red,
// green: a tangent-space vector, 0.5 = none); values are exact k/255
// (highDynamicRange false). Every output tiles: column 0 continues column
// size-1 and row 0 continues row size-1.
Image generateTexture(const GeneratorSpec& spec);

} // namespace fur
