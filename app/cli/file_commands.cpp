// validate, export, info, texture: the commands that read and write files
// without rendering.

#include "commands.hpp"
#include "stage_options.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/exchange/gltf_fur.hpp>
#include <fur/exchange/web_stage.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/preset_export.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/uv_islands.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/sources/sources.hpp>
#include <fur/texture/texture_generator.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace furcli {

namespace {

int validate(const std::vector<std::string>& files)
{
    int invalid = 0;
    for (const std::string& file : files) {
        try {
            const fur::Preset preset = fur::loadPresetFile(file);
            // Texture files are part of a valid preset: load them too.
            for (const auto* slot : {&preset.textures.diffuse, &preset.textures.alpha,
                                     &preset.textures.length, &preset.textures.direction}) {
                if (slot->kind == fur::TextureSlot::Kind::File) {
                    const std::string path = fur::resolvePresetRelativePath(slot->file, file);
                    try {
                        fur::loadImage(path);
                    } catch (const fur::Error& e) {
                        throw fur::Error(file + ": texture: " + e.what());
                    }
                }
            }
            std::cout << file << ": valid (" << preset.name << ")\n";
        } catch (const fur::Error& e) {
            ++invalid;
            std::cout << e.what() << "\n";
        }
    }
    return invalid == 0 ? 0 : 1;
}

struct ExportOptions {
    std::string preset;
    std::string out;  // a bundle folder, or
    std::string gltf; // a .glb, or
    std::string web;  // a web preview's folder
    fur::GltfFurExport mesh;
    std::string furScale;
    StageOptions stage; // --web: the stage the page lights the fur with
};

// The web runtime the build assembled (runtimes/CMakeLists.txt), or the
// copy $FUR_WEB_RUNTIME names.
std::filesystem::path webRuntimeFolder()
{
    const char* set = std::getenv("FUR_WEB_RUNTIME");
    const std::filesystem::path folder = set && *set ? set : FUR_WEB_RUNTIME_DIR;
    if (!std::filesystem::exists(folder / "index.html") || !std::filesystem::exists(folder / "fur/index.js"))
        throw fur::Error::at(
            folder.string(), "export --web",
            "not the web runtime (no index.html and fur/index.js): build the fur_web_runtime "
            "target, or name its folder with $FUR_WEB_RUNTIME");
    return folder;
}

// DIR as a self-contained web preview: the runtime, three.js and the page
// copied in, the fur as DIR/fur.glb.
void writeWebPreview(const std::string& dir)
{
    namespace fs = std::filesystem;
    const fs::path from = webRuntimeFolder();
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!ec)
        fs::copy(from, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec)
        throw fur::Error::at(dir, "export --web",
                             "cannot copy the web runtime from " + from.string() + ": " + ec.message());
}

int exportPreset(const ExportOptions& o)
{
    if (int(!o.out.empty()) + int(!o.gltf.empty()) + int(!o.web.empty()) != 1)
        throw UsageError(
            "export: give --out DIR (a bundle), --gltf FILE.glb or --web DIR (a web preview), one of them");
    if (o.web.empty() && o.stage.given())
        throw UsageError("export: --stage, --light and the other stage flags go with --web");
    const fur::PresetSource source = fur::loadPresetByNameOrFile(o.preset);
    if (!o.out.empty()) {
        if (o.mesh.mesh != "box" || !o.mesh.furOn.empty() || !o.mesh.furOff.empty() || !o.furScale.empty())
            throw UsageError("export: --mesh, --fur-on, --fur-off and --fur-scale go with --gltf or --web");
        const fur::ExportResult result = fur::exportPresetBundle(source.preset, source.path, o.out);
        for (const std::string& f : result.files)
            std::cout << "wrote " << f << "\n";
        return 0;
    }
    fur::GltfFurExport options = o.mesh;
    if (!o.furScale.empty()) {
        options.furScale = fur::parseFurScale(o.furScale);
        if (!options.furScale)
            throw UsageError("--fur-scale " + o.furScale + ": fit, real or a number above 0");
    }
    if (!options.furOn.empty() || !options.furOff.empty()) {
        // A name that matches no part is the command line's mistake.
        try {
            fur::bareParts(fur::loadMeshByNameOrFile(options.mesh).mesh, options.furOn, options.furOff);
        } catch (const fur::Error& e) {
            throw UsageError(e.what());
        }
    }
    const fur::Stage stage = o.stage.build();
    if (!o.web.empty())
        writeWebPreview(o.web);
    const std::string glb = o.web.empty() ? o.gltf : (std::filesystem::path(o.web) / "fur.glb").string();
    const fur::GltfFurExportResult result = fur::exportFurGltf(source.preset, source.path, options, glb);
    for (const std::string& w : result.warnings)
        std::cerr << "warning: " << w << "\n";
    if (!o.web.empty()) {
        // The stage the page lights a lit preset with (docs/web-runtime.md, "The stage").
        const fur::WebStage web = fur::webStageJson(stage, result.up);
        if (source.preset.shading.lit())
            for (const std::string& w : web.warnings)
                std::cerr << "warning: " << w << "\n";
        fur::writeFileAtomically((std::filesystem::path(o.web) / "stage.json").string(), web.json);
    }
    if (!o.web.empty())
        std::cout
            << "wrote " << (std::filesystem::path(o.web) / "index.html").string()
            << ": the web preview (open it through a web server; URL parameters in docs/web-runtime.md)\n";
    std::cout << "wrote " << glb << " (" << result.bytes << " bytes): " << source.preset.name << " on "
              << result.furredMaterials << " material(s) of " << o.mesh.mesh << ", fur scale "
              << result.furScale << " mesh units per preset unit\n";
    return 0;
}

std::string quoted(const std::string& name)
{
    return name.empty() ? "(unnamed)" : "'" + name + "'";
}

// Parts, skins, clips and morph targets of an imported scene.
void printScene(const fur::ImportedMesh& m, const std::optional<fur::EmbeddedFur>& embedded)
{
    if (!m.parts.empty()) {
        std::cout << "  parts:      " << m.parts.size() << " (node / mesh / materials)\n";
        for (const fur::ImportedPart& part : m.parts) {
            std::cout << "    " << quoted(part.node) << " / " << quoted(part.mesh) << " /";
            for (const std::string& material : part.materials)
                std::cout << " " << quoted(material);
            if (part.skin >= 0)
                std::cout << "; skin " << part.skin;
            if (part.morphTargets > 0)
                std::cout << "; " << part.morphTargets << " morph targets";
            std::cout << "\n";
        }
        // Without --fur-on/--fur-off: the embedded fur's parts, else the
        // skinned parts where there are some and props beside them, else
        // every part (fur/mesh/fur_parts.hpp).
        const std::vector<std::uint32_t> bare =
            embedded ? embedded->bareParts : fur::defaultBareParts(m.mesh);
        if (bare.empty()) {
            std::cout << "  fur:        on every part by default\n";
        } else {
            std::cout << (embedded ? "  fur:        on the parts the embedded fur names; bare:"
                                   : "  fur:        on the skinned parts by default; bare:");
            for (const std::uint32_t i : bare) {
                const fur::MeshPart& part = m.mesh.parts[i];
                std::cout << " " << quoted(part.node.empty() ? part.mesh : part.node);
            }
            std::cout << "\n";
        }
    }
    for (std::size_t i = 0; i < m.mesh.materials.size(); ++i) {
        const fur::MeshMaterial& material = m.mesh.materials[i];
        std::cout << "  material " << i << ": " << quoted(material.name) << ", base colour "
                  << material.baseColour.r << " " << material.baseColour.g << " " << material.baseColour.b
                  << " " << material.baseColour.a;
        if (material.fur)
            std::cout << ", fur";
        if (material.baseColourImage >= 0) {
            const fur::MeshImage& image = m.mesh.images[std::size_t(material.baseColourImage)];
            std::cout << " x texture "
                      << (image.path.empty() ? "(embedded, " + std::to_string(image.bytes->size()) + " bytes)"
                                             : image.path);
        }
        std::cout << "\n";
    }
    for (std::size_t i = 0; i < m.skins.size(); ++i)
        std::cout << "  skin " << i << ":     " << quoted(m.skins[i].name) << ", " << m.skins[i].joints
                  << " joints\n";
    if (m.mesh.deformation.morphed())
        std::cout << "  morph:      " << m.mesh.deformation.morphWeightCount << " weights\n";
    for (std::size_t i = 0; i < m.rig.clips.size(); ++i) {
        const fur::AnimationClip& clip = m.rig.clips[i];
        std::cout << "  clip " << i << ":     " << quoted(clip.name) << ", " << clip.duration << " s, "
                  << clip.channels.size() << " channels (";
        const char* names[] = {"translation", "rotation", "scale", "weights"};
        int counts[4] = {};
        for (const fur::AnimationChannel& c : clip.channels)
            ++counts[int(c.property)];
        bool first = true;
        for (int k = 0; k < 4; ++k)
            if (counts[k] > 0) {
                std::cout << (first ? "" : ", ") << counts[k] << " " << names[k];
                first = false;
            }
        std::cout << ")\n";
    }
}

// Each part's UV islands and what tiling by real size scales them by
// (docs/meshes.md, "Tiling by real size"): preset units on the surface per
// UV unit at the mesh's default fur scale and fur assignment.
void printUvIslands(const fur::Mesh& mesh)
{
    const fur::UvIslands found = fur::findUvIslands(mesh);
    const std::vector<std::uint32_t> bare = fur::defaultBareParts(mesh);
    const double furScale = fur::defaultFurScale(mesh).resolve(mesh, bare);
    std::cout << "  uv islands: " << found.islands.size()
              << " (tiling by real size: preset units per UV unit, at the default fur scale of " << furScale
              << " mesh units per preset unit)\n";
    const std::size_t parts = std::max<std::size_t>(mesh.parts.size(), 1);
    constexpr std::size_t kShown = 8;
    for (std::size_t p = 0; p < parts; ++p) {
        std::vector<const fur::UvIsland*> mine;
        for (const fur::UvIsland& island : found.islands)
            if (island.part == p)
                mine.push_back(&island);
        if (mesh.parts.empty())
            std::cout << "    mesh:";
        else
            std::cout << "    "
                      << quoted(mesh.parts[p].node.empty() ? mesh.parts[p].mesh : mesh.parts[p].node) << ":";
        std::cout << " " << mine.size() << (mine.size() == 1 ? " island" : " islands");
        if (std::binary_search(bare.begin(), bare.end(), std::uint32_t(p)))
            std::cout << " (bare by default)";
        std::cout << ":";
        for (std::size_t i = 0; i < mine.size() && i < kShown; ++i) {
            const double perUv = mine[i]->unitsPerUv() / furScale;
            std::cout << (i == 0 ? " " : ", ");
            if (perUv > 0.0)
                std::cout << perUv;
            else
                std::cout << "no UV area";
        }
        if (mine.size() > kShown)
            std::cout << " and " << mine.size() - kShown << " more";
        std::cout << "\n";
    }
}

int info(const std::string& mesh)
{
    const fur::ImportedMesh m = fur::loadMeshByNameOrFile(mesh);
    const fur::Bounds b = m.mesh.bounds();
    std::cout << mesh << "\n"
              << "  vertices:   " << m.mesh.vertexCount() << "\n"
              << "  triangles:  " << m.mesh.triangleCount() << "\n"
              << "  primitives: " << m.primitiveCount << "\n"
              << "  bounds:     (" << b.min.x << ", " << b.min.y << ", " << b.min.z << ") .. (" << b.max.x
              << ", " << b.max.y << ", " << b.max.z << ")\n"
              << "  size:       " << b.size().x << " x " << b.size().y << " x " << b.size().z << "\n"
              << "  attributes:";
    for (const std::string& a : m.attributes)
        std::cout << " " << a << (&a == &m.attributes.back() ? "" : ",");
    std::cout << "\n  length:     " << (m.mesh.hasLengthFactors() ? "per-vertex factors" : "none") << "\n";
    const glm::vec3 up = m.mesh.up;
    std::cout << "  up axis:    " << (up.y > 0.5f ? "+Y" : up.z > 0.5f ? "+Z" : "other") << "\n";
    std::optional<fur::EmbeddedFur> embedded;
    if (!fur::isBuiltinShapeName(mesh))
        embedded = fur::readEmbeddedFur(m.mesh, mesh);
    if (embedded) {
        std::cout << "  embedded:   fur '" << embedded->preset.name << "' (" << fur::kFurExtensionName
                  << "), fur scale " << embedded->furScale
                  << " mesh units per preset unit: fur render draws it without --preset\n";
        for (const std::string& w : embedded->warnings)
            std::cout << "  warning: " << w << "\n";
    }
    printScene(m, embedded);
    printUvIslands(m.mesh);
    for (const std::string& w : m.warnings)
        std::cout << "  warning: " << w << "\n";
    return 0;
}

void listGenerators()
{
    for (const fur::GeneratorInfo& g : fur::textureGenerators()) {
        std::cout << g.name << " ("
                  << (g.use == fur::TextureUse::Diffuse ? "diffuse"
                      : g.use == fur::TextureUse::Mask  ? "mask"
                                                        : "direction")
                  << "): " << g.description << "\n";
        for (const fur::GeneratorParam& p : g.params) {
            std::cout << "    " << p.name << " = ";
            if (p.kind == fur::GeneratorParam::Kind::Number)
                std::cout << p.defaultValue;
            else
                std::cout << p.defaultColour[0] << "," << p.defaultColour[1] << "," << p.defaultColour[2];
            std::cout << "  [" << p.minValue << ", " << p.maxValue << "]  " << p.description << "\n";
        }
    }
}

struct TextureOptions {
    std::string generator;
    std::uint64_t seed = 1;
    int size = 256;
    std::vector<std::string> params;
    std::string out;
    bool list = false;
};

int texture(const TextureOptions& o)
{
    if (o.list) {
        listGenerators();
        return 0;
    }
    if (o.generator.empty())
        throw UsageError("expected one generator name (fur texture --list shows them)");
    if (o.out.empty())
        throw UsageError("--out FILE.png is required");
    fur::GeneratorSpec spec;
    spec.seed = o.seed;
    spec.size = o.size;
    spec.name = o.generator;
    const fur::GeneratorInfo* info = fur::findGenerator(spec.name);
    if (!info)
        throw UsageError("unknown generator '" + spec.name + "' (fur texture --list shows them)");
    for (const std::string& p : o.params) {
        const auto eq = p.find('=');
        if (eq == std::string::npos)
            throw UsageError("--param expects NAME=VALUE, got '" + p + "'");
        const std::string name = p.substr(0, eq), value = p.substr(eq + 1);
        const fur::GeneratorParam* param = nullptr;
        for (const fur::GeneratorParam& gp : info->params)
            if (gp.name == name)
                param = &gp;
        if (param && param->kind == fur::GeneratorParam::Kind::Colour) {
            std::vector<double> c;
            if (!CLI::detail::lexical_conversion<std::vector<double>, std::vector<double>>(
                    CLI::detail::split(value, ','), c) ||
                c.size() != 3)
                throw UsageError("--param " + name + ": expected R,G,B, got '" + value + "'");
            spec.colours[name] = {c[0], c[1], c[2]};
        } else {
            double v = 0.0; // unknown names: validateGeneratorSpec reports them
            if (!CLI::detail::lexical_cast(value, v) || !std::isfinite(v))
                throw UsageError("--param " + name + ": '" + value + "' is not a number");
            spec.numbers[name] = v;
        }
    }
    fur::validateGeneratorSpec(spec);
    fur::writePng(fur::redGreenAsRgb(fur::generateTexture(spec)), o.out); // a direction map as RGB
    std::cout << "wrote " << o.out << " (" << spec.name << ", seed " << spec.seed << ", " << spec.size << "x"
              << spec.size << ")\n";
    return 0;
}

} // namespace

Command addValidateCommand(CLI::App& fur)
{
    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* app = fur.add_subcommand("validate", "check preset files");
    app->footer("Checks each preset file: JSON syntax, format and version, every value's type and range, "
                "generator names and parameters, and that texture files it names exist and load. Prints "
                "one line per problem; exit code 0 only if all are valid.");
    app->add_option("files", *files, "preset files")->required()->type_name("FILE");
    return {app, [files] { return validate(*files); }};
}

Command addExportCommand(CLI::App& fur)
{
    auto o = std::make_shared<ExportOptions>();
    CLI::App* app = fur.add_subcommand(
        "export", "write a preset as a portable bundle (JSON + textures) or a glTF binary");
    app->footer(
        "--out DIR: the preset (a file or a built-in name) as a portable bundle: the preset JSON "
        "with every value resolved, generated textures baked to PNG and texture files copied "
        "beside it. --gltf FILE.glb: the mesh with the preset on its furred materials "
        "(FURSTUDIO_shell_fur, every texture embedded, KHR_materials_sheen as the fallback; "
        "docs/gltf-extension.md); `fur render --mesh FILE.glb` draws it without --preset. --web DIR: "
        "that .glb as DIR/fur.glb with a page drawing it in any WebGL 2 browser, the three.js runtime "
        "and three.js beside it, no network needed (docs/web-runtime.md).");
    app->add_option("preset", o->preset, "preset file or built-in name")->required()->type_name("PRESET");
    app->add_option("--out", o->out, "bundle folder")->type_name("DIR");
    app->add_option("--gltf", o->gltf, "glTF binary to write")->type_name("FILE.glb");
    app->add_option("--web", o->web,
                    "web preview folder to write (index.html, fur.glb, the three.js runtime)")
        ->type_name("DIR");
    app->add_option("--mesh", o->mesh.mesh,
                    "with --gltf or --web: .gltf/.glb file or box, sphere, torus, plane")
        ->capture_default_str();
    app->add_option("--fur-on", o->mesh.furOn,
                    "with --gltf or --web: fur only on the parts with these node, mesh or "
                    "material names")
        ->type_name("NAME");
    app->add_option("--fur-off", o->mesh.furOff, "with --gltf or --web: no fur on the parts with these names")
        ->type_name("NAME");
    app->add_option(
           "--fur-scale", o->furScale,
           "with --gltf or --web: mesh units per preset unit, fit, real or a number (default: as fur render)")
        ->type_name("SCALE");
    // With --web: the stage the page's lights are made from, as fur render takes it.
    addStageOptions(*app, o->stage);
    return {app, [o] { return exportPreset(*o); }};
}

Command addInfoCommand(CLI::App& fur)
{
    auto mesh = std::make_shared<std::string>();
    CLI::App* app = fur.add_subcommand("info", "describe a mesh (glTF or built-in shape)");
    app->footer("Prints vertex and triangle counts, bounds, attributes and warnings of a glTF 2.0 file "
                "(.gltf or .glb) or a built-in shape (box, sphere, torus, plane). Exits non-zero with "
                "the reason when the file cannot be read.");
    app->add_option("mesh", *mesh, "glTF file or built-in shape")->required()->type_name("MESH");
    return {app, [mesh] { return info(*mesh); }};
}

Command addTextureCommand(CLI::App& fur)
{
    auto o = std::make_shared<TextureOptions>();
    CLI::App* app = fur.add_subcommand("texture", "write a procedural texture");
    app->footer("Writes a procedural texture. Colour parameters take R,G,B. --list shows every generator "
                "with its parameters, defaults and ranges.");
    app->add_option("generator", o->generator, "generator name (see --list)")->type_name("GENERATOR");
    app->add_option("--seed", o->seed, "random seed")->capture_default_str();
    app->add_option("--size", o->size, "width and height in pixels")->capture_default_str();
    app->add_option("--param", o->params, "a generator parameter; repeatable")
        ->type_name("NAME=VALUE")
        ->allow_extra_args(false);
    app->add_option("--out", o->out, "output PNG")->type_name("FILE.png");
    app->add_flag("--list", o->list, "list the generators and their parameters");
    return {app, [o] { return texture(*o); }};
}

} // namespace furcli
