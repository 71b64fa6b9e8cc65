#include "exchange/gltf_document.hpp"
#include "base/json_reader.hpp"
#include "mesh/gltf_materials.hpp"
#include "mesh/gltf_model.hpp"

#include <fur/base/error.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>

namespace fur::gltf {

namespace {

using nlohmann::json;

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;

template <typename T> std::span<const unsigned char> bytesOf(const std::vector<T>& values)
{
    return {reinterpret_cast<const unsigned char*>(values.data()), values.size() * sizeof(T)};
}

// A buffer's or an image's URI: decoded from a data URI or read from a file
// beside the glTF.
std::vector<unsigned char> uriBytes(const std::string& uri, const std::string& path, const std::string& what,
                                    std::string* mimeType = nullptr)
{
    if (uri.rfind("data:", 0) == 0) {
        std::vector<unsigned char> bytes;
        std::string mime;
        if (!tinygltf::IsDataURI(uri) || !tinygltf::DecodeDataURI(&bytes, mime, uri, 0, false))
            throw Error::at(path, what, "its data URI is not base64 data of a known type");
        if (mimeType)
            *mimeType = mime;
        return bytes;
    }
    if (uri.find("://") != std::string::npos)
        throw Error::at(path, what, "its uri \"" + uri + "\" is not a file beside the glTF");
    const std::filesystem::path file =
        (std::filesystem::path(path).parent_path() / std::filesystem::path(percentDecoded(uri)))
            .lexically_normal();
    try {
        return readFile(file.string());
    } catch (const Error& e) {
        throw Error::at(path, what, e.what());
    }
}

int addAccessor(Document& doc, int view, int componentType, std::size_t count, const char* type)
{
    json& accessors = doc.array("accessors");
    accessors.push_back(
        {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}});
    return int(accessors.size() - 1);
}

} // namespace

int Document::addView(std::span<const unsigned char> bytes, std::optional<int> target)
{
    bin.resize((bin.size() + 7) / 8 * 8, 0);
    const std::size_t offset = bin.size();
    bin.insert(bin.end(), bytes.begin(), bytes.end());
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}};
    if (target)
        view["target"] = *target;
    json& views = array("bufferViews");
    views.push_back(std::move(view));
    return int(views.size() - 1);
}

int Document::addTexture(std::span<const unsigned char> bytes, const std::string& mimeType,
                         const std::string& name)
{
    json& images = array("images");
    images.push_back({{"name", name}, {"bufferView", addView(bytes)}, {"mimeType", mimeType}});
    json& textures = array("textures");
    textures.push_back({{"name", name}, {"source", images.size() - 1}});
    return int(textures.size() - 1);
}

void Document::useExtension(const std::string& name)
{
    json& used = array("extensionsUsed");
    if (std::find(used.begin(), used.end(), name) == used.end())
        used.push_back(name);
}

json& Document::array(const char* key)
{
    json& a = root[key];
    if (!a.is_array())
        a = json::array();
    return a;
}

std::vector<unsigned char> Document::glb()
{
    bin.resize((bin.size() + 3) / 4 * 4, 0);
    if (!bin.empty())
        root["buffers"] = json::array({{{"byteLength", bin.size()}}});
    else
        root.erase("buffers");
    return buildGlb(root.dump(), bin);
}

std::string imageMimeType(std::span<const unsigned char> bytes)
{
    static const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() >= sizeof png && std::memcmp(bytes.data(), png, sizeof png) == 0)
        return "image/png";
    if (bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff)
        return "image/jpeg";
    return {};
}

Document fileDocument(const std::string& path)
{
    const std::vector<unsigned char> bytes = readFile(path);
    const Parts parts = splitGltf(bytes, path);
    fur::json::checkNesting(parts.json, path);
    Document doc;
    try {
        doc.root = json::parse(parts.json.begin(), parts.json.end());
    } catch (const json::exception& e) {
        throw Error::at(path, "", std::string("bad JSON: ") + e.what());
    }
    if (!doc.root.is_object())
        throw Error::at(path, "", "bad JSON: the root is not an object");

    // Every buffer into the one, where it starts there.
    std::vector<std::size_t> starts;
    if (const auto buffers = doc.root.find("buffers"); buffers != doc.root.end() && buffers->is_array()) {
        for (std::size_t i = 0; i < buffers->size(); ++i) {
            const json& buffer = (*buffers)[i];
            const std::string what = "/buffers/" + std::to_string(i);
            const std::string uri = buffer.is_object() ? buffer.value("uri", std::string()) : std::string();
            std::vector<unsigned char> data;
            if (uri.empty()) {
                if (!(i == 0 && parts.binary))
                    throw Error::at(path, what, "a buffer without uri that is not the GLB's first");
                data.assign(parts.bin.begin(), parts.bin.end());
            } else {
                data = uriBytes(uri, path, what);
            }
            const std::size_t length = buffer.is_object() && buffer.contains("byteLength") &&
                                               buffer["byteLength"].is_number_unsigned()
                                           ? buffer["byteLength"].get<std::size_t>()
                                           : data.size();
            if (length > data.size())
                throw Error::at(path, what,
                                "byteLength " + std::to_string(length) + " but only " +
                                    std::to_string(data.size()) + " bytes are there");
            doc.bin.resize((doc.bin.size() + 7) / 8 * 8, 0);
            starts.push_back(doc.bin.size());
            doc.bin.insert(doc.bin.end(), data.begin(), data.begin() + std::ptrdiff_t(length));
        }
    }
    if (const auto views = doc.root.find("bufferViews"); views != doc.root.end() && views->is_array())
        for (std::size_t i = 0; i < views->size(); ++i) {
            json& view = (*views)[i];
            const std::string what = "/bufferViews/" + std::to_string(i);
            if (!view.is_object() || !view.contains("buffer") || !view["buffer"].is_number_unsigned() ||
                view["buffer"].get<std::size_t>() >= starts.size())
                throw Error::at(path, what, "its buffer is not one of the file's");
            const std::size_t offset = view.value("byteOffset", std::size_t(0));
            view["byteOffset"] = starts[view["buffer"].get<std::size_t>()] + offset;
            view["buffer"] = 0;
        }
    // Images named by URI move into the buffer: a GLB is one file.
    if (const auto images = doc.root.find("images"); images != doc.root.end() && images->is_array())
        for (std::size_t i = 0; i < images->size(); ++i) {
            json& image = (*images)[i];
            if (!image.is_object() || !image.contains("uri") || !image["uri"].is_string())
                continue;
            std::string mime;
            const std::vector<unsigned char> data =
                uriBytes(image["uri"].get<std::string>(), path, "/images/" + std::to_string(i), &mime);
            if (mime.empty() || mime == "application/octet-stream")
                mime = imageMimeType(data);
            if (mime.empty())
                mime = image.value("mimeType", std::string());
            image.erase("uri");
            image["bufferView"] = doc.addView(data);
            if (!mime.empty())
                image["mimeType"] = mime;
        }
    return doc;
}

Document shapeDocument(const Mesh& mesh, const std::string& name)
{
    Document doc;
    doc.root["asset"] = {{"version", "2.0"}, {"generator", "Fur Studio"}};
    json attributes;
    const auto vertexAttribute = [&](const char* semantic, std::span<const unsigned char> data,
                                     const char* type) {
        const int view = doc.addView(data, kArrayBuffer);
        attributes[semantic] = addAccessor(doc, view, kFloat, mesh.vertexCount(), type);
    };
    vertexAttribute("POSITION", bytesOf(mesh.positions), "VEC3");
    json& position = doc.root["accessors"][attributes["POSITION"].get<std::size_t>()];
    // glTF's min and max are the float values themselves (the bounds hold
    // them exactly, as doubles).
    const Bounds bounds = mesh.bounds();
    position["min"] = {float(bounds.min.x), float(bounds.min.y), float(bounds.min.z)};
    position["max"] = {float(bounds.max.x), float(bounds.max.y), float(bounds.max.z)};
    vertexAttribute("NORMAL", bytesOf(mesh.normals), "VEC3");
    vertexAttribute("TEXCOORD_0", bytesOf(mesh.uvs), "VEC2");
    const std::vector<glm::vec4> tangents = tangentFrames(mesh);
    vertexAttribute("TANGENT", bytesOf(tangents), "VEC4");
    if (mesh.hasLengthFactors())
        vertexAttribute("_FURLENGTH", bytesOf(mesh.lengthFactors), "SCALAR");

    int indices = 0;
    if (mesh.vertexCount() <= 65535) {
        std::vector<std::uint16_t> narrow(mesh.indices.begin(), mesh.indices.end());
        indices = addAccessor(doc, doc.addView(bytesOf(narrow), kElementArrayBuffer), kUnsignedShort,
                              narrow.size(), "SCALAR");
    } else {
        indices = addAccessor(doc, doc.addView(bytesOf(mesh.indices), kElementArrayBuffer), kUnsignedInt,
                              mesh.indices.size(), "SCALAR");
    }
    doc.root["materials"] = json::array({{{"name", name}}});
    doc.root["meshes"] =
        json::array({{{"name", name},
                      {"primitives",
                       json::array({{{"attributes", attributes}, {"indices", indices}, {"material", 0}}})}}});
    doc.root["nodes"] = json::array({{{"name", name}, {"mesh", 0}}});
    doc.root["scenes"] = json::array({{{"nodes", json::array({0})}}});
    doc.root["scene"] = 0;
    return doc;
}

} // namespace fur::gltf
