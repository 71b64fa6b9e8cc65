#pragma once
// Private: the generator functions behind fur/texture_generator.hpp, grouped
// by file (strand masks in generators_masks.cpp, diffuse patterns in
// generators_patterns.cpp, direction maps in generators_direction.cpp) and
// collected into one registry.

#include <fur/texture/texture_generator.hpp>

#include "texture/procedural_noise.hpp"

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace fur {

// A validated spec with the info's defaults filled in for what it leaves out.
class GeneratorInput {
public:
    GeneratorInput(const GeneratorSpec& spec, const GeneratorInfo& info) : m_spec(spec), m_info(info) {}

    int size() const { return m_spec.size; }
    std::uint64_t seed() const { return m_spec.seed; }
    // Throws std::logic_error for a name the info does not declare: a bug in a
    // generator, not bad input (validateGeneratorSpec catches that earlier).
    float number(std::string_view name) const;
    // A Number parameter used as a whole count (lattice periods must be integers to tile).
    int count(std::string_view name) const;
    std::array<float, 3> colour(std::string_view name) const;

private:
    const GeneratorParam& param(std::string_view name, GeneratorParam::Kind kind) const;

    const GeneratorSpec& m_spec;
    const GeneratorInfo& m_info;
};

using GenerateFunction = Image (*)(const GeneratorInput&);

struct GeneratorEntry {
    GeneratorInfo info;
    GenerateFunction generate = nullptr;
};

// Each returns its file's generators in their registry order.
std::vector<GeneratorEntry> maskGeneratorEntries();
std::vector<GeneratorEntry> patternGeneratorEntries();
std::vector<GeneratorEntry> directionGeneratorEntries(); // generators_direction.cpp

// Helpers shared by the generator files.
GeneratorParam numberParam(std::string name, double defaultValue, double minValue, double maxValue,
                           std::string description);
GeneratorParam colourParam(std::string name, std::array<double, 3> defaultColour, std::string description);

// Colour helpers of the diffuse generators.
using Colour = std::array<float, 3>;

inline Colour mix(const Colour& a, const Colour& b, float t)
{
    return {noise::lerp(a[0], b[0], t), noise::lerp(a[1], b[1], t), noise::lerp(a[2], b[2], t)};
}

inline Colour scaled(const Colour& c, float k)
{
    return {c[0] * k, c[1] * k, c[2] * k};
}

// Writes an opaque RGBA texel, clamped to what a texture holds.
inline void setRgb(Image& image, int x, int y, const Colour& c)
{
    for (int i = 0; i < 3; ++i)
        image.at(x, y, i) = noise::clamp01(c[i]);
    image.at(x, y, 3) = 1.0f;
}

// Brightness of one hair against its neighbours: 1 +- amount/2.
inline float hairGrain(std::uint64_t seed, int x, int y, float amount)
{
    return 1.0f + amount * (noise::texelNoise(seed, x, y) - 0.5f);
}

// Moss clumps shared by the mossClumps mask and the moss pattern, so that with
// the same seed and clump count the light clump tops of the diffuse map sit on
// the tall clumps of the mask.
class MossClumps {
public:
    MossClumps(int clumps, std::uint64_t seed, float clumpSize, float heightVariation);
    // Height in [0, 1] of the overlapping clump domes at (u, v).
    float height(float u, float v) const;

private:
    noise::PeriodicCells m_cells;
    std::vector<float> m_inverseRadiusSquared; // per cell
    std::vector<float> m_height;               // per cell
};

} // namespace fur
