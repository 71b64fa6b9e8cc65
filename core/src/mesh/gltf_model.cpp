#include "mesh/gltf_model.hpp"
#include "base/json_reader.hpp"
#include "base/little_endian.hpp"
#include "mesh/gltf_materials.hpp"

#include <fur/base/error.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <string_view>

namespace fur::gltf {
namespace {

// Both tinygltf and the GLB header count bytes in 32 bits.
constexpr std::uint64_t kMaxFileSize = std::numeric_limits<std::uint32_t>::max() - 64;

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A; // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;  // "BIN\0"

// Only these top-level properties reach tinygltf; everything else (images,
// textures, samplers, materials, cameras, lights) is not used by the fur
// preview, and dropping it means tinygltf never opens an image file or fails
// on a broken texture. Materials and their base colour images are read from
// the JSON first (gltf_materials.hpp).
constexpr std::string_view kGeometryKeys[] = {
    "asset",     "scene",     "scenes",      "nodes",          "meshes",
    "accessors", "buffers",   "bufferViews", "extensionsUsed", "extensionsRequired",
    "skins",     "animations"};

// Extensions that store geometry somewhere we do not read.
constexpr std::string_view kUnsupportedGeometryExtensions[] = {
    "KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_meshopt_compression"};

[[noreturn]] void fail(const std::string& path, std::string_view reason)
{
    throw Error::at(path, "", reason);
}

void appendU32(std::vector<unsigned char>& out, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

} // namespace

std::vector<unsigned char> readFile(const std::string& path)
{
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status))
        fail(path, "file not found");
    if (!std::filesystem::is_regular_file(status))
        fail(path, "not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec)
        fail(path, "cannot read the file size: " + ec.message());
    if (size > kMaxFileSize)
        fail(path, "file of " + std::to_string(size) + " bytes is larger than glTF's 4 GiB limit");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, std::string("cannot open file: ") + std::strerror(errno));
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (static_cast<std::uintmax_t>(in.gcount()) != size)
        fail(path,
             "read error: got " + std::to_string(in.gcount()) + " of " + std::to_string(size) + " bytes");
    return bytes;
}

Parts splitGlb(std::span<const unsigned char> bytes, const std::string& path)
{
    const std::string have = std::to_string(bytes.size());
    if (bytes.size() < 12)
        fail(path, "truncated GLB: " + have + " bytes, the header alone needs 12");
    const std::uint32_t version = readU32(bytes.data() + 4);
    if (version != 2)
        fail(path, "GLB version " + std::to_string(version) + " is not supported (only glTF 2.0)");
    const std::uint32_t length = readU32(bytes.data() + 8);
    if (length > bytes.size())
        fail(path,
             "truncated GLB: the header says " + std::to_string(length) + " bytes but the file has " + have);
    Parts parts;
    parts.binary = true;
    bool haveJson = false;
    bool haveBin = false;
    std::size_t at = 12;
    for (int chunk = 0; at + 8 <= length; ++chunk) {
        const std::uint32_t chunkLength = readU32(bytes.data() + at);
        const std::uint32_t type = readU32(bytes.data() + at + 4);
        at += 8;
        if (chunkLength > length - at)
            fail(path, "truncated GLB: chunk " + std::to_string(chunk) + " claims " +
                           std::to_string(chunkLength) + " bytes but only " + std::to_string(length - at) +
                           " remain");
        const std::span<const unsigned char> body = bytes.subspan(at, chunkLength);
        if (chunk == 0) {
            if (type != kChunkJson)
                fail(path, "invalid GLB: the first chunk is not JSON");
            parts.json = std::string_view(reinterpret_cast<const char*>(body.data()), body.size());
            haveJson = true;
        } else if (type == kChunkBin && !haveBin) {
            parts.bin = body;
            haveBin = true;
        } // further chunks are extensions' business; the spec says to skip them
        at += chunkLength;
    }
    if (!haveJson)
        fail(path, "truncated GLB: no JSON chunk");
    // Exporters pad the JSON chunk with spaces, some wrongly with NULs.
    while (!parts.json.empty() && (parts.json.back() == '\0' || parts.json.back() == ' '))
        parts.json.remove_suffix(1);
    return parts;
}

namespace {

bool contains(std::span<const std::string_view> list, std::string_view s)
{
    return std::find(list.begin(), list.end(), s) != list.end();
}

// Checks the version and extensions, and strips the document down to geometry.
std::vector<std::string> keepGeometry(nlohmann::json& doc, const std::string& path)
{
    if (!doc.is_object())
        fail(path, "bad JSON: the root is not an object");
    const auto asset = doc.find("asset");
    if (asset == doc.end() || !asset->is_object() || !asset->contains("version") ||
        !(*asset)["version"].is_string())
        fail(path, "not a glTF 2.0 file: no asset.version");
    const std::string version = (*asset)["version"].get<std::string>();
    if (version.rfind("2.", 0) != 0)
        fail(path, "glTF version \"" + version + "\" is not supported (only 2.x)");

    std::vector<std::string> warnings;
    for (const char* key : {"extensionsRequired", "extensionsUsed"}) {
        const auto it = doc.find(key);
        if (it == doc.end() || !it->is_array())
            continue;
        const bool required = std::string_view(key) == "extensionsRequired";
        for (const nlohmann::json& name : *it) {
            if (!name.is_string() || !contains(kUnsupportedGeometryExtensions, name.get<std::string>()))
                continue;
            if (required)
                fail(path,
                     "geometry needs extension " + name.get<std::string>() + ", which is not supported");
            warnings.push_back("extension " + name.get<std::string>() +
                               " is not supported: its uncompressed fallback is imported");
        }
    }
    // What is dropped with the rest but a user may expect to see: the
    // tool's own cameras and stage draw the fur.
    if (const auto cameras = doc.find("cameras");
        cameras != doc.end() && cameras->is_array() && !cameras->empty())
        warnings.push_back(std::to_string(cameras->size()) +
                           " camera(s) in the file are not used: the fur is framed by the tool's own camera "
                           "(fur render --eye/--target to place one)");
    if (const auto extensions = doc.find("extensions"); extensions != doc.end() && extensions->is_object())
        if (const auto punctual = extensions->find("KHR_lights_punctual");
            punctual != extensions->end() && punctual->is_object())
            if (const auto lights = punctual->find("lights");
                lights != punctual->end() && lights->is_array() && !lights->empty())
                warnings.push_back(
                    std::to_string(lights->size()) +
                    " light(s) (KHR_lights_punctual) in the file are not used: the stage lights "
                    "the fur (fur render --stage/--light, the editor's Lighting dock)");
    for (auto it = doc.begin(); it != doc.end();) {
        if (contains(kGeometryKeys, it.key()))
            ++it;
        else
            it = doc.erase(it);
    }
    return warnings;
}

} // namespace

std::vector<unsigned char> buildGlb(const std::string& json, std::span<const unsigned char> bin)
{
    const std::size_t jsonPadded = (json.size() + 3) / 4 * 4;
    const std::size_t binPadded = (bin.size() + 3) / 4 * 4;
    const std::size_t total = 12 + 8 + jsonPadded + (bin.empty() ? 0 : 8 + binPadded);
    std::vector<unsigned char> glb;
    glb.reserve(total);
    appendU32(glb, kGlbMagic);
    appendU32(glb, 2);
    appendU32(glb, static_cast<std::uint32_t>(total));
    appendU32(glb, static_cast<std::uint32_t>(jsonPadded));
    appendU32(glb, kChunkJson);
    glb.insert(glb.end(), json.begin(), json.end());
    glb.resize(20 + jsonPadded, ' ');
    if (!bin.empty()) {
        appendU32(glb, static_cast<std::uint32_t>(binPadded));
        appendU32(glb, kChunkBin);
        glb.insert(glb.end(), bin.begin(), bin.end());
        glb.resize(total, 0);
    }
    return glb;
}

namespace {

// Images never reach tinygltf (keepGeometry drops them); should one ever get
// through, it must still not be decoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*)
{
    return true;
}

void appendLines(std::vector<std::string>& out, const std::string& text)
{
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
            line.pop_back();
        if (!line.empty())
            out.push_back("tinygltf: " + line);
    }
}

std::string oneLine(std::string text)
{
    std::replace(text.begin(), text.end(), '\n', ' ');
    while (!text.empty() && text.back() == ' ')
        text.pop_back();
    return text.empty() ? "tinygltf reported no reason" : text;
}

} // namespace

Parts splitGltf(std::span<const unsigned char> bytes, const std::string& path)
{
    if (bytes.size() >= 4 && readU32(bytes.data()) == kGlbMagic)
        return splitGlb(bytes, path);
    Parts parts;
    parts.json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return parts;
}

LoadedModel loadModel(const std::string& path)
{
    const std::vector<unsigned char> bytes = readFile(path);
    const Parts parts = splitGltf(bytes, path);

    json::checkNesting(parts.json, path); // tinygltf recurses once per level
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(parts.json.begin(), parts.json.end());
    } catch (const nlohmann::json::exception& e) {
        fail(path, std::string("bad JSON: ") + e.what());
    }
    LoadedModel loaded;
    MaterialsRead materials = readMaterials(doc, path, loaded.warnings);
    const std::vector<std::string> dropped = keepGeometry(doc, path);
    loaded.warnings.insert(loaded.warnings.end(), dropped.begin(), dropped.end());
    const std::string json = doc.dump();

    std::string baseDir = std::filesystem::path(path).parent_path().string();
    if (baseDir.empty())
        baseDir = ".";
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skipImage, nullptr);
    std::string err;
    std::string warn;
    bool ok = false;
    try {
        if (parts.binary) {
            const std::vector<unsigned char> glb = buildGlb(json, parts.bin);
            if (glb.size() > kMaxFileSize)
                fail(path, "GLB is larger than glTF's 4 GiB limit");
            ok = loader.LoadBinaryFromMemory(&loaded.model, &err, &warn, glb.data(),
                                             static_cast<unsigned int>(glb.size()), baseDir);
        } else {
            ok = loader.LoadASCIIFromString(&loaded.model, &err, &warn, json.data(),
                                            static_cast<unsigned int>(json.size()), baseDir);
        }
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        // tinygltf uses vector::at() in places, e.g. for a zero-length GLB buffer.
        fail(path, std::string("invalid glTF: ") + e.what());
    }
    if (!ok)
        fail(path, "invalid glTF: " + oneLine(err));
    // On success tinygltf's "errors" are properties it ignored, e.g. a
    // non-integer index: lossy, so the user hears about them.
    appendLines(loaded.warnings, err);
    appendLines(loaded.warnings, warn);
    attachBufferViewImages(materials, loaded.model, loaded.warnings);
    loaded.materials = std::move(materials.materials);
    loaded.images = std::move(materials.images);
    return loaded;
}

} // namespace fur::gltf
