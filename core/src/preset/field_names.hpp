#pragma once
// The JSON names of the preset's enumerations, in each enum's order: the
// reader and writer (preset_io.cpp) and the field table (preset_fields.cpp)
// spell them alike.

#include <array>
#include <string_view>

namespace fur::field_names {

inline constexpr std::array<std::string_view, 3> kInterpolations = {"linear", "constant", "smooth"};
inline constexpr std::array<std::string_view, 3> kLengthSources = {"none", "vertex", "texture"};
inline constexpr std::array<std::string_view, 2> kLengthMapSpaces = {"tiled", "mesh"};
inline constexpr std::array<std::string_view, 7> kChannels = {"auto",  "red",       "green", "blue",
                                                              "alpha", "luminance", "strand"};
inline constexpr std::array<std::string_view, 2> kShadingModels = {"unlit", "hair"};
inline constexpr std::array<std::string_view, 2> kProjections = {"uv", "triplanar"};
inline constexpr std::array<std::string_view, 2> kColourSpaces = {"srgb", "linear"};
inline constexpr std::array<std::string_view, 3> kSpecularMasks = {"none", "strand", "noise"};

} // namespace fur::field_names
