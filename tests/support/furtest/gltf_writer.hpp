#pragma once
// A hand-made glTF 2.0 writer for tests: JSON + one binary buffer, written
// embedded (data URI), external (.bin beside it) or as GLB. Test meshes are
// written by the tests themselves; nothing here is read from elsewhere.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace furtest {

using json = nlohmann::json;

// glTF component types and primitive modes.
namespace gltf_constants {
constexpr int kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126;
constexpr int kPoints = 0, kLines = 1, kStrip = 5, kFan = 6;
} // namespace gltf_constants
using namespace gltf_constants;

std::string base64(const std::vector<unsigned char>& in);
void writeBytes(const std::string& path, const void* data, std::size_t size);

enum class Storage { Embedded, External, Glb };

// A hand-made glTF document with one binary buffer.
struct Gltf {
    json doc = {{"asset", {{"version", "2.0"}}}};
    std::vector<unsigned char> bin;

    int push(const char* key, json value)
    {
        doc[key].push_back(std::move(value));
        return int(doc[key].size()) - 1;
    }
    template <class T> int view(const std::vector<T>& data, int stride = 0)
    {
        bin.resize((bin.size() + 3) / 4 * 4);
        json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", data.size() * sizeof(T)}};
        if (stride != 0)
            v["byteStride"] = stride;
        const auto* p = reinterpret_cast<const unsigned char*>(data.data());
        bin.insert(bin.end(), p, p + data.size() * sizeof(T));
        return push("bufferViews", v);
    }
    int accessor(int bufferView, int componentType, std::size_t count, const char* type,
                 bool normalized = false)
    {
        json a = {
            {"bufferView", bufferView}, {"componentType", componentType}, {"count", count}, {"type", type}};
        if (normalized)
            a["normalized"] = true;
        return push("accessors", a);
    }
    // With the min and max glTF asks for on positions and animation inputs.
    int floats(const std::vector<float>& data, const char* type, std::size_t components)
    {
        const int a = accessor(view(data), kFloat, data.size() / components, type);
        if (data.empty())
            return a;
        json lo = json::array(), hi = json::array();
        for (std::size_t c = 0; c < components; ++c) {
            float mn = data[c], mx = data[c];
            for (std::size_t i = c; i < data.size(); i += components) {
                mn = std::min(mn, data[i]);
                mx = std::max(mx, data[i]);
            }
            lo.push_back(mn);
            hi.push_back(mx);
        }
        doc["accessors"][std::size_t(a)]["min"] = lo;
        doc["accessors"][std::size_t(a)]["max"] = hi;
        return a;
    }
    template <class T> int indices(const std::vector<T>& data, int componentType)
    {
        return accessor(view(data), componentType, data.size(), "SCALAR");
    }
    // A node showing a one-primitive mesh, as a root of scene 0.
    int meshNode(json primitive, json node = json::object())
    {
        node["mesh"] = push("meshes", {{"primitives", json::array({std::move(primitive)})}});
        const int n = push("nodes", node);
        doc["scene"] = 0;
        doc["scenes"][0]["nodes"].push_back(n);
        return n;
    }

    std::string write(const std::string& path, Storage storage = Storage::Embedded) const;
};

} // namespace furtest
