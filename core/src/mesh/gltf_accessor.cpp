#include "mesh/gltf_accessor.hpp"

#include <fur/base/error.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <span>

namespace fur::gltf {
namespace {

// Element data is memcpy'd straight out of the little-endian glTF buffers.
static_assert(std::endian::native == std::endian::little, "the glTF reader assumes a little-endian host");

// Accessors without a bufferView are zeros (plus sparse values): their count is
// not bounded by any buffer, so it gets a fixed ceiling instead.
constexpr std::size_t kMaxCountWithoutBufferView = std::size_t(1) << 22;

class Reader {
public:
    Reader(const tinygltf::Model& model, int index, std::string_view source, const std::string& usage)
        : m_model(model), m_source(source), m_place("accessor " + std::to_string(index) + " (" + usage + ")")
    {
        if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
            fail("index is out of range (the file has " + std::to_string(model.accessors.size()) +
                 " accessors)");
        m_accessor = &model.accessors[static_cast<std::size_t>(index)];
    }

    const tinygltf::Accessor& accessor() const { return *m_accessor; }

    [[noreturn]] void fail(const std::string& reason) const { throw Error::at(m_source, m_place, reason); }

    // The bytes of bufferView `view`, checked against its buffer.
    std::span<const unsigned char> viewBytes(int view, const char* role) const
    {
        const auto& views = m_model.bufferViews;
        if (view < 0 || static_cast<std::size_t>(view) >= views.size())
            fail(std::string(role) + " bufferView " + std::to_string(view) +
                 " is out of range (the file has " + std::to_string(views.size()) + " bufferViews)");
        const tinygltf::BufferView& bv = views[static_cast<std::size_t>(view)];
        const std::string name = "bufferView " + std::to_string(view);
        if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m_model.buffers.size())
            fail(name + " refers to buffer " + std::to_string(bv.buffer) +
                 ", which is out of range (the file has " + std::to_string(m_model.buffers.size()) +
                 " buffers)");
        const std::vector<unsigned char>& data = m_model.buffers[static_cast<std::size_t>(bv.buffer)].data;
        if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
            fail(name + " (offset " + std::to_string(bv.byteOffset) + ", length " +
                 std::to_string(bv.byteLength) + ") reaches past the end of buffer " +
                 std::to_string(bv.buffer) + " (" + std::to_string(data.size()) + " bytes)");
        return {data.data() + bv.byteOffset, bv.byteLength};
    }

    std::size_t viewStride(int view) const
    {
        return m_model.bufferViews[static_cast<std::size_t>(view)].byteStride;
    }

private:
    const tinygltf::Model& m_model;
    std::string_view m_source;
    std::string m_place;
    const tinygltf::Accessor* m_accessor = nullptr;
};

std::size_t componentSize(int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0; // INT and DOUBLE are not valid glTF 2.0 accessor types
    }
}

int componentCount(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    case TINYGLTF_TYPE_MAT4:
        return 16;
    default:
        return 0;
    }
}

std::string typeName(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
        return "VEC2";
    case TINYGLTF_TYPE_VEC3:
        return "VEC3";
    case TINYGLTF_TYPE_VEC4:
        return "VEC4";
    case TINYGLTF_TYPE_MAT2:
        return "MAT2";
    case TINYGLTF_TYPE_MAT3:
        return "MAT3";
    case TINYGLTF_TYPE_MAT4:
        return "MAT4";
    default:
        return std::to_string(type);
    }
}

// Whether `count` elements of `elementSize` bytes, `stride` apart from
// `offset`, lie inside `length` bytes, i.e.
// offset + stride * (count - 1) + elementSize <= length, without overflow
// for any count a file may claim. `stride` >= `elementSize` >= 1.
bool fits(std::uint64_t offset, std::uint64_t count, std::uint64_t stride, std::uint64_t elementSize,
          std::uint64_t length)
{
    if (offset > length)
        return false;
    if (count == 0)
        return true;
    if (elementSize > length - offset)
        return false;
    return count - 1 <= (length - offset - elementSize) / stride;
}

std::uint32_t readUnsigned(const unsigned char* p, int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    default: {
        std::uint32_t v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    }
}

// Normalised integers follow the glTF spec: signed ones map to [-1, 1] with
// the most negative value clamped, unsigned ones to [0, 1].
float readComponent(const unsigned char* p, int componentType, bool normalized)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t v;
        std::memcpy(&v, p, sizeof v);
        return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, sizeof v);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, sizeof v);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    default: {
        float v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    }
}

// Where an accessor's elements are, all checked.
struct Layout {
    std::size_t count = 0;
    std::size_t elementSize = 0;
    std::span<const unsigned char> dense; // from the accessor's byteOffset on; empty without a bufferView
    bool hasDense = false;
    std::size_t stride = 0;
    std::size_t sparseCount = 0;
    int sparseIndexType = 0;
    std::span<const unsigned char> sparseIndices;
    std::span<const unsigned char> sparseValues;
};

Layout checkLayout(const Reader& r, std::size_t elementSize)
{
    const tinygltf::Accessor& a = r.accessor();
    Layout l;
    l.count = a.count;
    l.elementSize = elementSize;
    if (a.bufferView != -1) {
        const std::span<const unsigned char> view = r.viewBytes(a.bufferView, "its");
        const std::size_t declared = r.viewStride(a.bufferView);
        if (declared != 0 && declared < elementSize)
            r.fail("byteStride " + std::to_string(declared) + " of bufferView " +
                   std::to_string(a.bufferView) + " is smaller than the element size " +
                   std::to_string(elementSize));
        l.stride = declared != 0 ? declared : elementSize;
        if (!fits(a.byteOffset, a.count, l.stride, elementSize, view.size()))
            r.fail("count " + std::to_string(a.count) + " of " + std::to_string(elementSize) +
                   "-byte elements, stride " + std::to_string(l.stride) + ", from offset " +
                   std::to_string(a.byteOffset) + " reads past the end of bufferView " +
                   std::to_string(a.bufferView) + " (" + std::to_string(view.size()) + " bytes)");
        l.dense = view.subspan(a.byteOffset);
        l.hasDense = true;
    } else if (a.count > kMaxCountWithoutBufferView) {
        r.fail("count " + std::to_string(a.count) + " is too large for an accessor without a bufferView");
    }

    if (!a.sparse.isSparse)
        return l;
    const auto& s = a.sparse;
    if (s.count < 1 || static_cast<std::size_t>(s.count) > a.count)
        r.fail("sparse count " + std::to_string(s.count) + " is not within 1.." + std::to_string(a.count));
    l.sparseCount = static_cast<std::size_t>(s.count);
    l.sparseIndexType = s.indices.componentType;
    const std::size_t indexSize = componentSize(l.sparseIndexType);
    if (indexSize == 0 || l.sparseIndexType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        l.sparseIndexType == TINYGLTF_COMPONENT_TYPE_SHORT ||
        l.sparseIndexType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        r.fail("sparse indices have component type " + std::to_string(l.sparseIndexType) +
               " (need unsigned byte, short or int)");
    const std::span<const unsigned char> indices = r.viewBytes(s.indices.bufferView, "sparse indices");
    const std::span<const unsigned char> values = r.viewBytes(s.values.bufferView, "sparse values");
    if (s.indices.byteOffset < 0 ||
        !fits(std::uint64_t(s.indices.byteOffset), l.sparseCount, indexSize, indexSize, indices.size()))
        r.fail("sparse indices (" + std::to_string(l.sparseCount) + " from offset " +
               std::to_string(s.indices.byteOffset) + ") read past the end of bufferView " +
               std::to_string(s.indices.bufferView));
    if (s.values.byteOffset < 0 ||
        !fits(std::uint64_t(s.values.byteOffset), l.sparseCount, elementSize, elementSize, values.size()))
        r.fail("sparse values (" + std::to_string(l.sparseCount) + " from offset " +
               std::to_string(s.values.byteOffset) + ") read past the end of bufferView " +
               std::to_string(s.values.bufferView));
    l.sparseIndices = indices.subspan(static_cast<std::size_t>(s.indices.byteOffset));
    l.sparseValues = values.subspan(static_cast<std::size_t>(s.values.byteOffset));
    return l;
}

// Decodes every element into `out` (`width` values each): dense first, then
// the sparse substitutions. Only called once checkLayout() has bounded the
// count by real bytes, so the allocation here is never a file's bluff.
template <class T, class Decode>
void gather(const Reader& r, const Layout& l, std::size_t width, std::vector<T>& out, Decode decode)
{
    out.assign(l.count * width, T{});
    if (l.hasDense)
        for (std::size_t i = 0; i < l.count; ++i)
            decode(l.dense.data() + i * l.stride, out.data() + i * width);
    const std::size_t indexSize = componentSize(l.sparseIndexType);
    for (std::size_t k = 0; k < l.sparseCount; ++k) {
        const std::uint32_t target = readUnsigned(l.sparseIndices.data() + k * indexSize, l.sparseIndexType);
        if (target >= l.count)
            r.fail("sparse index " + std::to_string(target) + " (entry " + std::to_string(k) +
                   ") is beyond the count " + std::to_string(l.count));
        decode(l.sparseValues.data() + k * l.elementSize, out.data() + std::size_t(target) * width);
    }
}

} // namespace

FloatAccessor readFloatAccessor(const tinygltf::Model& model, int index, std::initializer_list<int> types,
                                std::string_view source, const std::string& usage)
{
    const Reader r(model, index, source, usage);
    const tinygltf::Accessor& a = r.accessor();
    if (std::find(types.begin(), types.end(), a.type) == types.end()) {
        std::string allowed;
        for (const int t : types)
            allowed += (allowed.empty() ? "" : " or ") + typeName(t);
        r.fail("type " + typeName(a.type) + " is not allowed here (need " + allowed + ")");
    }
    const int componentType = a.componentType;
    const std::size_t size = componentSize(componentType);
    if (size == 0 || componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        r.fail("component type " + std::to_string(componentType) +
               " is not allowed for vertex data (need float, byte, unsigned byte, short or unsigned short)");
    const int components = componentCount(a.type);
    // Integer matrices pad their columns to 4 bytes (glTF §3.6.2.4); only
    // float ones (inverse bind matrices) are read, which have no padding.
    if ((a.type == TINYGLTF_TYPE_MAT2 || a.type == TINYGLTF_TYPE_MAT3 || a.type == TINYGLTF_TYPE_MAT4) &&
        componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        r.fail("matrices must be float here");
    const Layout l = checkLayout(r, size * std::size_t(components));

    FloatAccessor out;
    out.count = l.count;
    out.components = components;
    const bool normalized = a.normalized;
    gather(r, l, std::size_t(components), out.values, [&](const unsigned char* p, float* dst) {
        for (int c = 0; c < components; ++c)
            dst[c] = readComponent(p + std::size_t(c) * size, componentType, normalized);
    });
    if (componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        for (std::size_t i = 0; i < out.values.size(); ++i)
            if (!std::isfinite(out.values[i]))
                r.fail("element " + std::to_string(i / std::size_t(components)) + " component " +
                       std::to_string(i % std::size_t(components)) + " is not finite (" +
                       std::to_string(out.values[i]) + ")");
    return out;
}

std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int index, std::size_t vertexCount,
                                             std::string_view source, const std::string& usage)
{
    const Reader r(model, index, source, usage);
    const tinygltf::Accessor& a = r.accessor();
    if (a.type != TINYGLTF_TYPE_SCALAR)
        r.fail("type " + typeName(a.type) + " is not allowed for indices (need SCALAR)");
    const int componentType = a.componentType;
    if (componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        r.fail("component type " + std::to_string(componentType) +
               " is not allowed for indices (need unsigned byte, short or int)");
    const Layout l = checkLayout(r, componentSize(componentType));
    std::vector<std::uint32_t> out;
    gather(r, l, 1, out,
           [&](const unsigned char* p, std::uint32_t* dst) { *dst = readUnsigned(p, componentType); });
    for (std::size_t i = 0; i < out.size(); ++i)
        if (out[i] >= vertexCount)
            r.fail("index value " + std::to_string(out[i]) + " at position " + std::to_string(i) +
                   " is beyond the vertex count " + std::to_string(vertexCount));
    return out;
}

} // namespace fur::gltf
