// validate, export, info, texture: the commands that read and write files
// without rendering.

#include "commands.hpp"

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/preset/preset_export.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/preset/sources.hpp>
#include <fur/texture/texture_generator.hpp>

#include <iostream>

namespace furcli {

const char* const kValidateHelp = R"(usage: fur validate FILE...

Checks each preset file: JSON syntax, format and version, every value's type
and range, generator names and parameters, and that texture files it names
exist and load. Prints one line per problem; exit code 0 only if all are valid.
)";

const char* const kExportHelp = R"(usage: fur export PRESET --out DIR

Writes the preset (a file or a built-in name) as a portable bundle in DIR: the
preset JSON with every value resolved, generated textures baked to PNG and
texture files copied beside it.
)";

const char* const kInfoHelp = R"(usage: fur info MESH

Prints vertex and triangle counts, bounds, attributes and warnings of a glTF
2.0 file (.gltf or .glb) or a built-in shape (box, sphere, torus, plane).
Exits non-zero with the reason when the file cannot be read.
)";

const char* const kTextureHelp =
    R"(usage: fur texture GENERATOR [--seed N] [--size S] [--param NAME=VALUE]... --out FILE.png
       fur texture --list

Writes a procedural texture. Colour parameters take R,G,B. --list shows every
generator with its parameters, defaults and ranges.
)";

int validateCommand(Arguments& args)
{
    const std::vector<std::string> files = args.positionals();
    if (files.empty())
        throw UsageError("no preset file given");
    int invalid = 0;
    for (const std::string& file : files) {
        try {
            const fur::Preset preset = fur::loadPresetFile(file);
            // Texture files are part of a valid preset: load them too.
            for (const auto* slot :
                 {&preset.textures.diffuse, &preset.textures.alpha, &preset.textures.length}) {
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

int exportCommand(Arguments& args)
{
    const auto out = args.option("--out");
    const std::vector<std::string> rest = args.positionals();
    if (rest.size() != 1)
        throw UsageError("expected one preset");
    if (!out)
        throw UsageError("--out DIR is required");
    const fur::PresetSource source = fur::loadPresetByNameOrFile(rest[0]);
    const fur::ExportResult result = fur::exportPresetBundle(source.preset, source.path, *out);
    for (const std::string& f : result.files)
        std::cout << "wrote " << f << "\n";
    return 0;
}

int infoCommand(Arguments& args)
{
    const std::vector<std::string> rest = args.positionals();
    if (rest.size() != 1)
        throw UsageError("expected one mesh");
    const fur::ImportedMesh m = fur::loadMeshByNameOrFile(rest[0]);
    const fur::Bounds b = m.mesh.bounds();
    std::cout << rest[0] << "\n"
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
    for (const std::string& w : m.warnings)
        std::cout << "  warning: " << w << "\n";
    return 0;
}

namespace {

void listGenerators()
{
    for (const fur::GeneratorInfo& g : fur::textureGenerators()) {
        std::cout << g.name << " (" << (g.use == fur::TextureUse::Diffuse ? "diffuse" : "mask")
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

} // namespace

int textureCommand(Arguments& args)
{
    if (args.flag("--list")) {
        listGenerators();
        return 0;
    }
    fur::GeneratorSpec spec;
    const std::string seed = args.option("--seed").value_or("1");
    if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos || seed.size() > 19)
        throw UsageError("--seed: '" + seed + "' is not a non-negative integer");
    spec.seed = std::stoull(seed);
    spec.size = parseInteger(args.option("--size").value_or("256"), "--size");
    const std::vector<std::string> params = args.options("--param");
    const auto out = args.option("--out");
    const std::vector<std::string> rest = args.positionals();
    if (rest.size() != 1)
        throw UsageError("expected one generator name (fur texture --list shows them)");
    if (!out)
        throw UsageError("--out FILE.png is required");
    spec.name = rest[0];
    const fur::GeneratorInfo* info = fur::findGenerator(spec.name);
    if (!info)
        throw UsageError("unknown generator '" + spec.name + "' (fur texture --list shows them)");
    for (const std::string& p : params) {
        const auto eq = p.find('=');
        if (eq == std::string::npos)
            throw UsageError("--param expects NAME=VALUE, got '" + p + "'");
        const std::string name = p.substr(0, eq), value = p.substr(eq + 1);
        const fur::GeneratorParam* param = nullptr;
        for (const fur::GeneratorParam& gp : info->params)
            if (gp.name == name)
                param = &gp;
        if (param && param->kind == fur::GeneratorParam::Kind::Colour) {
            const auto c = parseList(value, 3, "--param " + name);
            spec.colours[name] = {c[0], c[1], c[2]};
        } else {
            spec.numbers[name] =
                parseNumber(value, "--param " + name); // unknown names: validate reports them
        }
    }
    fur::validateGeneratorSpec(spec);
    fur::writePng(fur::generateTexture(spec), *out);
    std::cout << "wrote " << *out << " (" << spec.name << ", seed " << spec.seed << ", " << spec.size << "x"
              << spec.size << ")\n";
    return 0;
}

} // namespace furcli
