#pragma once
// Internal to the glTF importer: reading accessors with every index, count,
// offset and stride checked against the buffers first, so a lying file gets
// an error before anything is allocated for it, never an out-of-bounds read.

#include "mesh/gltf_model.hpp"

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace fur::gltf {

struct FloatAccessor {
    std::vector<float> values; // count * components, element after element
    std::size_t count = 0;
    int components = 0;
};

// Accessor `index` as floats: float, or (KHR_mesh_quantization) byte, unsigned
// byte, short or unsigned short, normalised or not; dense data plus sparse
// substitution. `types` lists the allowed TINYGLTF_TYPE_* values. Float data
// must be finite. `usage` names the use in messages, e.g.
// "mesh 0 'Body' primitive 1 POSITION". Throws fur::Error naming `source`.
FloatAccessor readFloatAccessor(const tinygltf::Model& model, int index, std::initializer_list<int> types,
                                std::string_view source, const std::string& usage);

// Index accessor `index` (SCALAR unsigned byte, short or int); every value
// must be below `vertexCount`.
std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int index, std::size_t vertexCount,
                                             std::string_view source, const std::string& usage);

} // namespace fur::gltf
