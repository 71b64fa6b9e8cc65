// A glTF file's FURSTUDIO_shell_fur read back into a preset
// (docs/gltf-extension.md).

#include "exchange/gltf_fur_fields.hpp"
#include "mesh/gltf_model.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/exchange/gltf_fur.hpp>
#include <fur/preset/preset_io.hpp>

#include <nlohmann/json.hpp>
#include <xxhash.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace fur {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string env(const char* name)
{
    const char* value = std::getenv(name);
    return value ? value : "";
}

// The image's bytes written once under their hash: the same texture in many
// files, or read many times, is one file.
std::string cachedImage(const MeshImage& image)
{
    const std::vector<unsigned char> bytes = image.bytes ? *image.bytes : gltf::readFile(image.path);
    char name[17];
    std::snprintf(name, sizeof name, "%016llx",
                  static_cast<unsigned long long>(XXH3_64bits(bytes.data(), bytes.size())));
    const bool jpeg = bytes.size() >= 2 && bytes[0] == 0xff && bytes[1] == 0xd8;
    const fs::path folder = embeddedTextureFolder();
    const fs::path file = folder / (std::string(name) + (jpeg ? ".jpg" : ".png"));
    std::error_code ec;
    if (fs::exists(file, ec) && fs::file_size(file, ec) == bytes.size())
        return file.string();
    fs::create_directories(folder, ec);
    if (ec)
        throw Error::at(folder.string(), "",
                        "cannot create the folder for embedded textures: " + ec.message());
    writeFileAtomically(file.string(),
                        std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    return file.string();
}

} // namespace

std::string embeddedTextureFolder()
{
    if (const std::string set = env("FUR_EMBEDDED_TEXTURES"); !set.empty())
        return set;
    fs::path cache;
    if (const std::string xdg = env("XDG_CACHE_HOME"); !xdg.empty())
        cache = xdg;
    else if (const std::string home = env("HOME"); !home.empty())
        cache = fs::path(home) / ".cache";
    else
        cache = fs::temp_directory_path();
    return (cache / "furstudio" / "embedded-textures").string();
}

std::optional<EmbeddedFur> readEmbeddedFur(const Mesh& mesh, const std::string& path)
{
    EmbeddedFur out;
    int first = -1;
    for (std::uint32_t p = 0; p < mesh.parts.size(); ++p) {
        const int m = mesh.parts[p].material;
        const bool furred = m >= 0 && mesh.materials[std::size_t(m)].fur.has_value();
        if (!furred) {
            out.bareParts.push_back(p);
            continue;
        }
        if (first < 0) {
            first = m;
        } else if (m != first && mesh.materials[std::size_t(m)].fur->extension !=
                                     mesh.materials[std::size_t(first)].fur->extension) {
            const std::string warning = "materials " + std::to_string(first) + " and " + std::to_string(m) +
                                        " carry different fur: the first's is drawn on every furred part";
            if (std::find(out.warnings.begin(), out.warnings.end(), warning) == out.warnings.end())
                out.warnings.push_back(warning);
        }
    }
    if (first < 0)
        return std::nullopt;

    const MaterialFur& fur = *mesh.materials[std::size_t(first)].fur;
    const std::string place =
        "/materials/" + std::to_string(first) + "/extensions/" + std::string(kFurExtensionName);
    json extension;
    try {
        extension = json::parse(fur.extension);
    } catch (const json::exception& e) {
        throw Error::at(path, place, e.what());
    }
    if (!extension.is_object() || !extension.contains("preset") || !extension["preset"].is_object())
        throw Error::at(path, place, "not an object with a \"preset\" object");
    const auto scale = extension.find("furScale");
    if (scale == extension.end() || !scale->is_number() || !(scale->get<double>() > 0.0) ||
        !std::isfinite(scale->get<double>()))
        throw Error::at(path, place + "/furScale", "not a number above 0");
    out.furScale = scale->get<double>();

    json& preset = extension["preset"];
    if (preset.contains("textures") && preset["textures"].is_object())
        for (const char* slot : kFurSlotNames) {
            json& textures = preset["textures"];
            if (!textures.contains(slot) || !textures[slot].is_object() ||
                !textures[slot].contains(kFurSlotTexture))
                continue;
            const std::string slotPlace = place + "/preset/textures/" + slot;
            const auto image = std::find_if(fur.images.begin(), fur.images.end(),
                                            [&](const MaterialFur::SlotImage& s) { return s.slot == slot; });
            if (image == fur.images.end() || image->image < 0)
                throw Error::at(path, slotPlace,
                                image == fur.images.end() ? "its texture was not read" : image->problem);
            if (textures[slot].contains("file"))
                throw Error::at(path, slotPlace, "both \"file\" and \"texture\"");
            try {
                textures[slot]["file"] = cachedImage(mesh.images[std::size_t(image->image)]);
            } catch (const Error& e) {
                throw Error::at(path, slotPlace, e.what());
            }
            textures[slot].erase(kFurSlotTexture);
        }
    out.preset = parsePreset(preset.dump(), path + ": " + place + "/preset");
    return out;
}

} // namespace fur
