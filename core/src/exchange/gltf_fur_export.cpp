// fur export --gltf: the mesh and, on its furred materials, the preset
// (docs/gltf-extension.md).

#include "exchange/gltf_document.hpp"
#include "exchange/gltf_fur_fields.hpp"
#include "mesh/gltf_model.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/exchange/gltf_fur.hpp>
#include <fur/image/colour_space.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/material/preset_export.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/sources/sources.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

namespace fur {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A folder of its own under the system's temporary one, removed with it.
class TemporaryFolder {
public:
    TemporaryFolder()
    {
        std::string pattern = (fs::temp_directory_path() / "fur-gltf-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw Error::at(pattern, "export", "cannot create a temporary folder");
        m_path = pattern;
    }
    ~TemporaryFolder()
    {
        std::error_code ec;
        fs::remove_all(m_path, ec);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const fs::path& path() const { return m_path; }

private:
    fs::path m_path;
};

// The fur's colour as a viewer without the extension shows it: the diffuse
// map's mean (the furred parts' base colours for a "mesh" slot, white
// without one) times the ramp's colour along the height, each height
// weighted by the ramp's alpha (what shows of it), decoded to linear light
// as glTF's factors are.
glm::dvec3 meanFurColour(const Preset& resolved, const std::string& presetFile, const Mesh& mesh,
                         const std::vector<std::uint32_t>& bare)
{
    glm::dvec3 diffuse(1.0);
    const TextureSlot& slot = resolved.textures.diffuse;
    if (slot.kind == TextureSlot::Kind::File) {
        const Image image =
            loadSlot(slot, TextureUse::Diffuse, presetFile, "/textures/diffuse", nullptr, 256);
        glm::dvec3 sum(0.0);
        const std::size_t texels = std::size_t(image.width) * std::size_t(image.height);
        for (std::size_t i = 0; i < texels; ++i)
            for (int c = 0; c < 3; ++c)
                sum[c] += image.pixels[i * std::size_t(image.channels) +
                                       std::size_t(std::min(c, image.channels - 1))];
        if (texels > 0)
            diffuse = sum / double(texels);
    } else if (slot.kind == TextureSlot::Kind::Mesh) {
        glm::dvec3 sum(0.0);
        int n = 0;
        for (std::uint32_t p = 0; p < mesh.parts.size(); ++p) {
            if (std::binary_search(bare.begin(), bare.end(), p))
                continue;
            const int m = mesh.parts[p].material;
            sum += m >= 0 ? glm::dvec3(mesh.materials[std::size_t(m)].baseColour) : glm::dvec3(1.0);
            ++n;
        }
        if (n > 0)
            diffuse = sum / double(n);
    }
    glm::dvec3 ramp(0.0);
    double weight = 0.0;
    constexpr int kHeights = 64;
    for (int i = 0; i < kHeights; ++i) {
        const glm::dvec4 c = resolved.ramp.sample((i + 0.5) / kHeights);
        const double a = std::clamp(c.a, 0.0, 1.0);
        ramp += glm::dvec3(c) * a;
        weight += a;
    }
    ramp = weight > 0.0 ? ramp / weight : glm::dvec3(resolved.ramp.sample(0.5));
    const glm::dvec3 encoded = glm::clamp(diffuse * ramp, 0.0, 1.0);
    return slot.colourSpace == ColourSpace::Linear ? encoded : srgbToLinear(encoded);
}

// Sheen roughness from the strands' highlight: the primary lobe's exponent
// n as a Beckmann roughness sqrt(2 / (n + 2)); a preset without the hair
// model has no highlight to go by and takes the broadest sheen, 1.
double sheenRoughness(const Preset& preset)
{
    if (!preset.shading.lit())
        return 1.0;
    return std::clamp(std::sqrt(2.0 / (preset.shading.primary.exponent + 2.0)), 0.0, 1.0);
}

// A baked or copied slot's file as glTF can hold it: PNG and JPEG as they
// are, anything else (EXR, TIFF, TGA...) as a 16-bit PNG.
std::vector<unsigned char> slotImageBytes(const std::string& file, const std::string& slot,
                                          const fs::path& scratch, std::vector<std::string>& warnings)
{
    std::vector<unsigned char> bytes = gltf::readFile(file);
    if (!gltf::imageMimeType(bytes).empty())
        return bytes;
    const LoadedImage loaded = loadImage(file);
    const fs::path png = scratch / (slot + "-converted.png");
    writePng16(loaded.image, png.string());
    warnings.push_back("/textures/" + slot + ": " + fs::path(file).filename().string() +
                       " is not PNG or JPEG, which glTF holds: stored as a 16-bit PNG" +
                       (loaded.image.highDynamicRange ? " (values outside [0, 1] clamped)" : ""));
    return gltf::readFile(png.string());
}

// Which primitive of which glTF mesh each part is, and whether it has fur.
// A mesh drawn by two nodes cannot say "fur" for one and not the other.
std::map<std::pair<int, int>, bool> furOfPrimitives(const Mesh& mesh, const std::vector<std::uint32_t>& bare,
                                                    const json& root, const std::string& path)
{
    std::map<std::pair<int, int>, bool> furOf;
    for (std::uint32_t p = 0; p < mesh.parts.size(); ++p) {
        const MeshPart& part = mesh.parts[p];
        const int meshIndex = root.at("nodes").at(std::size_t(part.sourceNode)).at("mesh").get<int>();
        const bool furred = !std::binary_search(bare.begin(), bare.end(), p);
        const auto [at, added] = furOf.emplace(std::pair(meshIndex, part.sourcePrimitive), furred);
        if (!added && at->second != furred)
            throw Error::at(
                path, "/meshes/" + std::to_string(meshIndex),
                "mesh '" + part.mesh +
                    "' is drawn by nodes with fur and without; a glTF material "
                    "cannot say both (give the nodes meshes of their own, or --fur-on/--fur-off by mesh)");
    }
    return furOf;
}

// The materials the furred primitives draw with, made so: a material shared
// with a bare primitive is copied for the furred ones, a primitive without
// one gets a new one.
std::set<int> furredMaterials(gltf::Document& doc, const std::map<std::pair<int, int>, bool>& furOf)
{
    json& meshes = doc.array("meshes");
    json& materials = doc.array("materials");
    std::set<int> bareUse;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        json& primitives = meshes[m]["primitives"];
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            const auto found = furOf.find({int(m), int(p)});
            if ((found == furOf.end() || !found->second) && primitives[p].contains("material"))
                bareUse.insert(primitives[p]["material"].get<int>());
        }
    }
    std::set<int> furred;
    std::map<int, int> copyOf;
    int added = -1;
    for (const auto& [key, fur] : furOf) {
        if (!fur)
            continue;
        json& primitive = meshes[std::size_t(key.first)]["primitives"][std::size_t(key.second)];
        if (!primitive.contains("material")) {
            if (added < 0) {
                materials.push_back({{"name", "fur"}});
                added = int(materials.size() - 1);
            }
            primitive["material"] = added;
        } else if (const int m = primitive["material"].get<int>(); bareUse.count(m)) {
            auto [at, isNew] = copyOf.emplace(m, 0);
            if (isNew) {
                json copy = materials[std::size_t(m)];
                copy["name"] = copy.value("name", "material " + std::to_string(m)) + " (fur)";
                materials.push_back(std::move(copy));
                at->second = int(materials.size() - 1);
            }
            primitive["material"] = at->second;
        }
        furred.insert(primitive["material"].get<int>());
    }
    return furred;
}

} // namespace

GltfFurExportResult exportFurGltf(const Preset& preset, const std::string& presetPath,
                                  const GltfFurExport& options, const std::string& outGlb,
                                  const UnsavedSlotImages& unsaved)
{
    GltfFurExportResult result;
    const bool shape = isBuiltinShapeName(options.mesh);
    if (!shape && !fs::is_regular_file(options.mesh))
        throw Error::at(options.mesh, "export",
                        options.mesh == "critter"
                            ? "the built-in critter's skin is made by formula and has no glTF form here: "
                              "export a built-in shape (box, sphere, torus, plane) or a .gltf/.glb"
                            : "not a built-in shape (box, sphere, torus, plane) nor a .gltf/.glb file");
    const ImportedMesh imported = loadMeshByNameOrFile(options.mesh);
    const Mesh& mesh = imported.mesh;
    std::vector<std::uint32_t> bare;
    if (options.bareParts) {
        bare = *options.bareParts;
        std::sort(bare.begin(), bare.end());
        if (!bare.empty() && bare.back() >= mesh.parts.size())
            throw Error::at(options.mesh, "export",
                            "bare part " + std::to_string(bare.back()) + " of a mesh with " +
                                std::to_string(mesh.parts.size()) + " parts");
    } else {
        bare = bareParts(mesh, options.furOn, options.furOff);
    }
    result.up = glm::dvec3(mesh.up);
    result.furScale = options.furScale.value_or(defaultFurScale(mesh)).resolve(mesh, bare);

    // The bundle export resolves every slot to a file: generated ones baked.
    const TemporaryFolder scratch;
    const ExportResult bundle =
        exportPresetBundle(preset, presetPath, (scratch.path() / "bundle").string(), unsaved);
    const Preset resolved = loadPresetFile(bundle.presetFile);

    gltf::Document doc = shape ? gltf::shapeDocument(mesh, options.mesh) : gltf::fileDocument(options.mesh);

    json presetJson = json::parse(presetToJson(resolved));
    const std::pair<const char*, const TextureSlot*> slots[] = {{"diffuse", &resolved.textures.diffuse},
                                                                {"alpha", &resolved.textures.alpha},
                                                                {"length", &resolved.textures.length},
                                                                {"direction", &resolved.textures.direction}};
    for (const auto& [name, slot] : slots) {
        if (slot->kind != TextureSlot::Kind::File)
            continue;
        const std::string file = resolvePresetRelativePath(slot->file, bundle.presetFile);
        const std::vector<unsigned char> bytes = slotImageBytes(file, name, scratch.path(), result.warnings);
        const int texture = doc.addTexture(bytes, gltf::imageMimeType(bytes), std::string("fur ") + name);
        json& entry = presetJson["textures"][name];
        entry.erase("file");
        entry[kFurSlotTexture] = {{"index", texture}};
    }

    json extension = {{"preset", presetJson}, {"furScale", result.furScale}};
    if (mesh.up != glm::vec3(0.0f, 1.0f, 0.0f))
        extension["up"] = {mesh.up.x, mesh.up.y, mesh.up.z};
    const glm::dvec3 colour = meanFurColour(resolved, bundle.presetFile, mesh, bare);
    const json sheen = {{"sheenColorFactor", {colour.r, colour.g, colour.b}},
                        {"sheenRoughnessFactor", sheenRoughness(resolved)}};

    std::set<int> furred;
    if (shape) {
        furred.insert(0);
        // The shape's own material: the fur's colour, not metal, rough.
        doc.root["materials"][0]["pbrMetallicRoughness"] = {
            {"baseColorFactor", {colour.r, colour.g, colour.b, 1.0}},
            {"metallicFactor", 0.0},
            {"roughnessFactor", 1.0}};
    } else {
        furred = furredMaterials(doc, furOfPrimitives(mesh, bare, doc.root, options.mesh));
    }
    json& materials = doc.array("materials");
    for (const int m : furred) {
        json& extensions = materials[std::size_t(m)]["extensions"];
        extensions[std::string(kFurExtensionName)] = extension;
        extensions["KHR_materials_sheen"] = sheen;
    }
    if (!furred.empty()) {
        doc.useExtension(std::string(kFurExtensionName));
        doc.useExtension("KHR_materials_sheen");
    }
    result.furredMaterials = furred.size();

    const std::vector<unsigned char> glb = doc.glb();
    if (const fs::path folder = fs::path(outGlb).parent_path(); !folder.empty()) {
        std::error_code ec;
        fs::create_directories(folder, ec);
        if (ec)
            throw Error::at(outGlb, "export", "cannot create its folder: " + ec.message());
    }
    writeFileAtomically(outGlb, std::string_view(reinterpret_cast<const char*>(glb.data()), glb.size()));
    result.bytes = glb.size();
    return result;
}

} // namespace fur
