#include "mesh/gltf_materials.hpp"
#include "mesh/gltf_model.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

namespace fur::gltf {
namespace {

const nlohmann::json* arrayItem(const nlohmann::json& doc, const char* key, const nlohmann::json& index)
{
    const auto it = doc.find(key);
    if (it == doc.end() || !it->is_array() || !index.is_number_integer())
        return nullptr;
    const auto i = index.get<std::int64_t>();
    if (i < 0 || std::uint64_t(i) >= it->size() || !(*it)[std::size_t(i)].is_object())
        return nullptr;
    return &(*it)[std::size_t(i)];
}

std::string stringOr(const nlohmann::json& o, const char* key, std::string fallback = {})
{
    const auto it = o.find(key);
    return it != o.end() && it->is_string() ? it->get<std::string>() : fallback;
}

int hexDigit(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

} // namespace

std::string percentDecoded(const std::string& uri)
{
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && hexDigit(uri[i + 1]) >= 0 && hexDigit(uri[i + 2]) >= 0) {
            out.push_back(char(hexDigit(uri[i + 1]) * 16 + hexDigit(uri[i + 2])));
            i += 2;
        } else {
            out.push_back(uri[i]);
        }
    }
    return out;
}

namespace {

bool hasScheme(const std::string& uri)
{
    const std::size_t colon = uri.find(':');
    // "C:/..." is a path on Windows, "http:" a scheme; one letter is a drive.
    return colon != std::string::npos && colon > 1 && uri.find('/') > colon;
}

// The glTF image `index` as a MeshImage, or the reason it cannot be one.
struct ImageRead {
    std::optional<MeshImage> image;
    int bufferView = -1;
    std::string problem;
};

ImageRead readImage(const nlohmann::json& doc, const nlohmann::json& index, const std::string& path)
{
    ImageRead read;
    const nlohmann::json* image = arrayItem(doc, "images", index);
    if (!image) {
        read.problem = "its image is not in the file's image list";
        return read;
    }
    const std::string name = stringOr(*image, "name");
    MeshImage out;
    out.label = path + ": image " + index.dump() + (name.empty() ? "" : " \"" + name + "\"");
    out.mimeType = stringOr(*image, "mimeType");
    const std::string uri = stringOr(*image, "uri");
    const auto view = image->find("bufferView");
    if (!uri.empty() && view != image->end()) {
        read.problem = "its image has both a uri and a bufferView";
    } else if (view != image->end()) {
        if (!view->is_number_integer() || view->get<std::int64_t>() < 0) {
            read.problem = "its image's bufferView is not an index";
        } else {
            read.bufferView = int(std::min<std::int64_t>(view->get<std::int64_t>(), INT32_MAX));
            read.image = std::move(out);
        }
    } else if (uri.rfind("data:", 0) == 0) {
        std::vector<unsigned char> bytes;
        std::string mime;
        if (!tinygltf::IsDataURI(uri) || !tinygltf::DecodeDataURI(&bytes, mime, uri, 0, false) ||
            bytes.empty()) {
            read.problem = "its image's data URI is not base64 data of a known type";
        } else {
            out.mimeType = mime.empty() ? out.mimeType : mime;
            out.bytes = std::make_shared<const std::vector<unsigned char>>(std::move(bytes));
            read.image = std::move(out);
        }
    } else if (uri.empty()) {
        read.problem = "its image has neither a uri nor a bufferView";
    } else if (hasScheme(uri)) {
        read.problem = "its image's uri \"" + uri + "\" is not a file beside the glTF";
    } else {
        const std::filesystem::path folder = std::filesystem::path(path).parent_path();
        out.path = (folder / std::filesystem::path(percentDecoded(uri))).lexically_normal().string();
        read.image = std::move(out);
    }
    return read;
}

// A texture reference ({"index": N, "texCoord": 0}) followed to its image,
// read once however many references name it.
struct TextureRead {
    int image = -1; // into read.images
    std::string problem;
};

TextureRead readTexture(const nlohmann::json& doc, const nlohmann::json& info, const std::string& path,
                        MaterialsRead& read, std::map<std::string, std::size_t>& imageOf)
{
    TextureRead out;
    if (!info.is_object() || !info.contains("index")) {
        out.problem = "the texture reference has no index";
        return out;
    }
    if (info.contains("texCoord") && !(info["texCoord"].is_number_integer() && info["texCoord"] == 0)) {
        out.problem = "it reads TEXCOORD_" + info["texCoord"].dump() + ", only TEXCOORD_0 is imported";
        return out;
    }
    const nlohmann::json* texture = arrayItem(doc, "textures", info["index"]);
    if (!texture) {
        out.problem = "texture " + info["index"].dump() + " is not in the file's texture list";
        return out;
    }
    if (!texture->contains("source")) {
        out.problem =
            "the texture's image is only given by an extension (KTX2, WebP), which is not supported";
        return out;
    }
    const nlohmann::json& source = (*texture)["source"];
    const std::string key = source.dump();
    if (const auto known = imageOf.find(key); known != imageOf.end()) {
        out.image = int(known->second);
        return out;
    }
    ImageRead image = readImage(doc, source, path);
    if (!image.image) {
        out.problem = image.problem;
        return out;
    }
    imageOf[key] = read.images.size();
    out.image = int(read.images.size());
    if (image.bufferView >= 0)
        read.pending.push_back({read.images.size(), image.bufferView});
    read.images.push_back(std::move(*image.image));
    return out;
}

// The fur extension kept as text for fur/exchange/gltf_fur.hpp to read,
// with the images its slots' textures name ("texture": {"index": N}) and
// the up axis it was authored with.
MaterialFur readFur(const nlohmann::json& doc, const nlohmann::json& fur, const std::string& path,
                    MaterialsRead& read, std::map<std::string, std::size_t>& imageOf,
                    const std::string& which, std::vector<std::string>& warnings)
{
    MaterialFur out;
    out.extension = fur.dump();
    if (!fur.is_object())
        return out; // the reader says what is wrong with it
    if (const auto preset = fur.find("preset"); preset != fur.end() && preset->is_object())
        if (const auto textures = preset->find("textures");
            textures != preset->end() && textures->is_object())
            for (const char* slot : {"diffuse", "alpha", "length", "direction"}) {
                const auto s = textures->find(slot);
                if (s == textures->end() || !s->is_object() || !s->contains("texture"))
                    continue;
                const TextureRead texture = readTexture(doc, (*s)["texture"], path, read, imageOf);
                out.images.push_back({slot, texture.image, texture.problem});
            }
    if (const auto up = fur.find("up"); up != fur.end()) {
        bool ok = up->is_array() && up->size() == 3;
        glm::vec3 axis(0.0f);
        for (std::size_t c = 0; ok && c < 3; ++c) {
            ok = (*up)[c].is_number() && std::isfinite((*up)[c].get<double>());
            if (ok)
                axis[int(c)] = float((*up)[c].get<double>());
        }
        if (ok && std::abs(glm::length(axis) - 1.0f) < 1e-3f)
            out.up = glm::normalize(axis);
        else
            warnings.push_back(which + ": " + std::string(kFurExtensionName) +
                               "'s up is not a unit vector of three numbers: glTF's +Y is used");
    }
    return out;
}

} // namespace

MaterialsRead readMaterials(const nlohmann::json& doc, const std::string& path,
                            std::vector<std::string>& warnings)
{
    MaterialsRead read;
    const auto list = doc.find("materials");
    if (list == doc.end() || !list->is_array())
        return read;
    read.materials.resize(list->size());
    std::map<std::string, std::size_t> imageOf; // glTF image index -> into read.images
    for (std::size_t i = 0; i < read.materials.size(); ++i) {
        const nlohmann::json& m = (*list)[i];
        if (!m.is_object())
            continue;
        MeshMaterial& material = read.materials[i];
        material.name = stringOr(m, "name");
        const std::string which =
            "material " + std::to_string(i) + (material.name.empty() ? "" : " \"" + material.name + "\"");
        if (const auto ext = m.find("extensions"); ext != m.end() && ext->is_object())
            if (const auto fur = ext->find(std::string(kFurExtensionName)); fur != ext->end())
                material.fur = readFur(doc, *fur, path, read, imageOf, which, warnings);
        const auto pbr = m.find("pbrMetallicRoughness");
        if (pbr == m.end() || !pbr->is_object())
            continue;
        if (pbr->contains("baseColorFactor")) {
            const nlohmann::json& f = (*pbr)["baseColorFactor"];
            bool ok = f.is_array() && f.size() == 4;
            glm::dvec4 colour(1.0);
            for (std::size_t c = 0; ok && c < 4; ++c) {
                ok = f[c].is_number() && f[c].get<double>() >= 0.0 && f[c].get<double>() <= 1.0;
                if (ok)
                    colour[int(c)] = f[c].get<double>();
            }
            if (ok)
                material.baseColour = colour;
            else
                warnings.push_back(
                    which + " has a baseColorFactor that is not four numbers in [0, 1]: white is used");
        }
        const auto info = pbr->find("baseColorTexture");
        if (info == pbr->end())
            continue;
        if (info->is_object() && info->contains("extensions") && (*info)["extensions"].is_object() &&
            (*info)["extensions"].contains("KHR_texture_transform"))
            warnings.push_back(which +
                               ": KHR_texture_transform is not supported, the texture is read untransformed");
        const TextureRead texture = readTexture(doc, *info, path, read, imageOf);
        if (texture.image >= 0)
            material.baseColourImage = texture.image;
        else
            warnings.push_back(which + ": its base colour texture is not used (" + texture.problem +
                               "); the base colour factor alone colours it");
    }
    return read;
}

void attachBufferViewImages(MaterialsRead& read, const tinygltf::Model& model,
                            std::vector<std::string>& warnings)
{
    std::vector<char> lost(read.images.size(), 0);
    for (const MaterialsRead::PendingView& p : read.pending) {
        const std::size_t v = std::size_t(p.bufferView);
        bool ok = v < model.bufferViews.size();
        if (ok) {
            const tinygltf::BufferView& view = model.bufferViews[v];
            ok = view.buffer >= 0 && std::size_t(view.buffer) < model.buffers.size();
            if (ok) {
                const std::vector<unsigned char>& data = model.buffers[std::size_t(view.buffer)].data;
                ok = view.byteLength > 0 && view.byteOffset <= data.size() &&
                     view.byteLength <= data.size() - view.byteOffset;
                if (ok)
                    read.images[p.image].bytes = std::make_shared<const std::vector<unsigned char>>(
                        data.begin() + std::ptrdiff_t(view.byteOffset),
                        data.begin() + std::ptrdiff_t(view.byteOffset + view.byteLength));
            }
        }
        if (!ok) {
            warnings.push_back(read.images[p.image].label + ": buffer view " + std::to_string(p.bufferView) +
                               " is not a run of bytes in a buffer; the base colour factor alone is used");
            lost[p.image] = 1;
        }
    }
    read.pending.clear();
    // Drop the images that could not be attached, renumbering the rest.
    std::vector<int> renumbered(read.images.size(), -1);
    std::vector<MeshImage> kept;
    for (std::size_t i = 0; i < read.images.size(); ++i)
        if (!lost[i]) {
            renumbered[i] = int(kept.size());
            kept.push_back(std::move(read.images[i]));
        }
    read.images = std::move(kept);
    for (MeshMaterial& m : read.materials) {
        if (m.baseColourImage >= 0)
            m.baseColourImage = renumbered[std::size_t(m.baseColourImage)];
        if (m.fur)
            for (MaterialFur::SlotImage& slot : m.fur->images)
                if (slot.image >= 0) {
                    slot.image = renumbered[std::size_t(slot.image)];
                    if (slot.image < 0)
                        slot.problem = "its image's buffer view is not a run of bytes in a buffer";
                }
    }
}

} // namespace fur::gltf
