#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/material/preset_export.hpp>
#include <fur/preset/preset_io.hpp>

#include <cctype>
#include <filesystem>

namespace fur {

namespace fs = std::filesystem;

std::string fileSafeName(const std::string& name)
{
    std::string out;
    for (unsigned char c : name) {
        if (std::isalnum(c))
            out += char(std::tolower(c));
        else if (!out.empty() && out.back() != '-')
            out += '-';
    }
    while (!out.empty() && out.back() == '-')
        out.pop_back();
    return out.empty() ? "preset" : out;
}

namespace {

void exportSlot(TextureSlot& slot, TextureUse use, const std::string& role, const std::string& presetPath,
                const fs::path& outDir, ExportResult& result, const Image* unsaved = nullptr)
{
    // The mesh's own colour stays the mesh's: there is no image to write.
    if (slot.kind == TextureSlot::Kind::None || slot.kind == TextureSlot::Kind::Mesh)
        return;
    fs::path written;
    if (unsaved && slot.kind == TextureSlot::Kind::File) {
        written = outDir / (role + ".png");
        writePng16(*unsaved, written.string());
        slot.file = written.filename().string();
    } else if (slot.kind == TextureSlot::Kind::Generator) {
        written = outDir / (role + ".png");
        // The image exactly as the renderer gets it (masks as one channel; a
        // direction map's red and green, blue 0: PNG has no two-channel colour).
        const Image image = loadSlot(slot, use, presetPath, "/textures/" + role);
        writePng(redGreenAsRgb(image), written.string());
        slot = TextureSlot::fromFile(written.filename().string());
        // A strand mask's three channels are read back as three.
        slot.channel =
            use == TextureUse::Strand && image.channels == 3 ? MaskChannel::Strand : MaskChannel::Red;
    } else {
        const fs::path source = resolvePresetRelativePath(slot.file, presetPath);
        written = outDir / (role + source.extension().string());
        std::error_code ec;
        fs::copy_file(source, written, fs::copy_options::overwrite_existing, ec);
        if (ec)
            throw Error::at(source.string(), "export",
                            "cannot copy to " + written.string() + ": " + ec.message());
        slot.file = written.filename().string();
    }
    result.files.push_back(written.string());
}

} // namespace

ExportResult exportPresetBundle(const Preset& preset, const std::string& presetPath,
                                const std::string& outDir, const UnsavedSlotImages& unsaved,
                                const std::string& jsonName)
{
    ExportResult result;
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec)
        throw Error::at(outDir, "export", "cannot create the folder: " + ec.message());
    Preset resolved = preset;
    exportSlot(resolved.textures.diffuse, TextureUse::Diffuse, "diffuse", presetPath, outDir, result);
    exportSlot(resolved.textures.alpha, TextureUse::Strand, "alpha", presetPath, outDir, result);
    exportSlot(resolved.textures.length, TextureUse::Mask, "length", presetPath, outDir, result,
               unsaved.length);
    exportSlot(resolved.textures.direction, TextureUse::Direction, "direction", presetPath, outDir, result,
               unsaved.direction);
    const fs::path json =
        fs::path(outDir) / ((jsonName.empty() ? fileSafeName(preset.name) : jsonName) + ".json");
    savePresetFile(resolved, json.string());
    result.presetFile = json.string();
    result.files.push_back(json.string());
    return result;
}

} // namespace fur
