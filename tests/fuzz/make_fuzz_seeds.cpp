// Writes the fuzzers' seed corpora, made by the project itself:
//   <out>/preset  every built-in preset, one with every field set, and
//                 nesting 100,000 levels deep (arrays; objects in a value)
//   <out>/stage   stage files: the default, four lights, an environment, deep nesting
//   <out>/gltf    small meshes as .gltf (embedded buffers), u16 and u32 indices, COLOR_0;
//                 a skinned, animated tube, a morphing plane, a scene of named parts
//   <out>/glb     the same as .glb; .gltf also a document nested 100,000 deep
//   <out>/image   a generated texture in every format the image target picks
//                 (first byte = the extension index, as image_fuzzer reads it)
#include <fur/image/image_io.hpp>
#include <fur/lighting/stage_io.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/texture/texture_generator.hpp>

#include <tiny_gltf.h>

#include "furtest/test_meshes.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;

namespace {

void writeBytes(const fs::path& path, const std::string& bytes)
{
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

std::string readBytes(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <typename T> int appendView(tinygltf::Model& model, const std::vector<T>& values, int target)
{
    std::vector<unsigned char>& data = model.buffers[0].data;
    while (data.size() % 4)
        data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data.insert(data.end(), bytes, bytes + view.byteLength);
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size()) - 1;
}

int addAccessor(tinygltf::Model& model, int view, int componentType, int type, std::size_t count)
{
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return int(model.accessors.size()) - 1;
}

tinygltf::Model meshModel(const fur::Mesh& mesh, bool wideIndices, bool colours)
{
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.buffers.resize(1);
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    const int pos = addAccessor(model, appendView(model, mesh.positions, TINYGLTF_TARGET_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, mesh.positions.size());
    const fur::Bounds b = mesh.bounds();
    model.accessors[std::size_t(pos)].minValues = {b.min.x, b.min.y, b.min.z};
    model.accessors[std::size_t(pos)].maxValues = {b.max.x, b.max.y, b.max.z};
    prim.attributes["POSITION"] = pos;
    prim.attributes["NORMAL"] =
        addAccessor(model, appendView(model, mesh.normals, TINYGLTF_TARGET_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, mesh.normals.size());
    prim.attributes["TEXCOORD_0"] =
        addAccessor(model, appendView(model, mesh.uvs, TINYGLTF_TARGET_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, mesh.uvs.size());
    if (colours) {
        std::vector<float> rgb;
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            rgb.insert(rgb.end(), {float(i % 7) / 6.0f, 0.5f, 0.5f});
        prim.attributes["COLOR_0"] =
            addAccessor(model, appendView(model, rgb, TINYGLTF_TARGET_ARRAY_BUFFER),
                        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, mesh.positions.size());
    }
    if (wideIndices) {
        prim.indices =
            addAccessor(model, appendView(model, mesh.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, mesh.indices.size());
    } else {
        const std::vector<std::uint16_t> narrow(mesh.indices.begin(), mesh.indices.end());
        prim.indices =
            addAccessor(model, appendView(model, narrow, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, narrow.size());
    }
    tinygltf::Mesh m;
    m.primitives.push_back(prim);
    model.meshes.push_back(m);
    tinygltf::Node node;
    node.mesh = 0;
    node.translation = {1.0, 2.0, 3.0};
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return model;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUTPUT_FOLDER\n", argv[0]);
        return 2;
    }
    const fs::path out = argv[1];
    for (const char* sub : {"preset", "stage", "gltf", "glb", "image"})
        fs::create_directories(out / sub);

    for (const fur::BuiltinPreset& b : fur::builtinPresets())
        writeBytes(out / "preset" / (b.id + ".json"), b.json);
    fur::Preset full = fur::defaultPreset();
    full.textures.alpha = fur::TextureSlot::fromFile("mask.png");
    full.textures.alpha.channel = fur::MaskChannel::Luminance;
    full.length.source = fur::LengthSource::Vertex;
    full.lod.enabled = true;
    full.ramp.interpolation = fur::RampInterpolation::Smooth;
    full.ramp.stops.push_back({0.5, {2.0, 0.1, 0.1, 0.5}});
    full.motion = {0.05, 4.0};
    full.groom = {0.6, 2.0, 0.3, {0.0, -1.0, 0.0}};
    full.textures.direction = fur::TextureSlot::fromGenerator({"swirl", 3, 64, {{"scale", 4.0}}, {}});
    full.textures.diffuse = fur::TextureSlot::fromMesh();
    writeBytes(out / "preset" / "every-field.json", fur::presetToJson(full));
    // Nesting deep enough to overflow a recursive reader (about 200 KB; the
    // fuzz runs take inputs up to 1 MiB).
    const std::string deepArrays = std::string(100000, '[') + std::string(100000, ']');
    writeBytes(out / "preset" / "deep-arrays.json", deepArrays);
    std::string deepObjects = "{\"format\": ";
    for (int i = 0; i < 100000; ++i)
        deepObjects += "{\"a\":";
    deepObjects += "0" + std::string(100001, '}');
    writeBytes(out / "preset" / "deep-objects.json", deepObjects);
    fur::Stage stage = fur::defaultStage();
    writeBytes(out / "stage" / "default.json", fur::stageToJson(stage));
    stage.lights.push_back({200.0, -10.0, {0.5, 0.25, 2.0}, 3.0, fur::LightSpace::World});
    stage.ambient.kind = fur::AmbientKind::None;
    writeBytes(out / "stage" / "four-lights.json", fur::stageToJson(stage));
    stage.ambient.kind = fur::AmbientKind::Environment;
    stage.ambient.environmentFile = "missing.hdr";
    writeBytes(out / "stage" / "environment.json", fur::stageToJson(stage));
    writeBytes(out / "stage" / "deep-arrays.json", deepArrays);
    writeBytes(out / "gltf" / "deep-extras.gltf",
               "{\"asset\": {\"version\": \"2.0\"}, \"extras\": " + deepArrays + "}");

    tinygltf::TinyGLTF writer;
    int n = 0;
    for (const fur::Mesh& mesh : {fur::makePlane(25.0, 2), fur::makeUvSphere(10.0, 6, 3)}) {
        for (bool wide : {false, true}) {
            tinygltf::Model model = meshModel(mesh, wide, wide);
            const std::string stem = "mesh" + std::to_string(n++);
            writer.WriteGltfSceneToFile(&model, (out / "gltf" / (stem + ".gltf")).string(), true, true, false,
                                        false);
            writer.WriteGltfSceneToFile(&model, (out / "glb" / (stem + ".glb")).string(), true, true, false,
                                        true);
        }
    }

    // Skins (two joint sets, 302 joints), clips of every interpolation,
    // morph targets and named parts with materials (tests/support's scenes).
    furtest::writeBendingCylinder((out / "gltf" / "skinned.gltf").string());
    furtest::writeBendingCylinder((out / "gltf" / "skinned-set1.gltf").string(), {5123, 5123, true, 300});
    furtest::writeMorphingPlane((out / "gltf" / "morphing.gltf").string());
    furtest::writeTowerOnGround((out / "gltf" / "parts.gltf").string());
    furtest::writeTexturedTowerOnGround((out / "gltf" / "textured.gltf").string(),
                                        furtest::Storage::Embedded);
    furtest::writeTexturedTowerOnGround((out / "glb" / "textured.glb").string(), furtest::Storage::Glb);

    const char* suffixes[] = {".png", ".jpg", ".tga", ".bmp", ".tif", ".exr", ".hdr"}; // image_fuzzer's order
    fur::GeneratorSpec spec;
    spec.name = "leopard";
    spec.size = 8;
    fur::Image texture = fur::generateTexture(spec);
    const fs::path scratch = out / "image-scratch";
    fs::create_directories(scratch);
    for (std::size_t i = 0; i < std::size(suffixes); ++i) {
        const fs::path file = scratch / (std::string("seed") + suffixes[i]);
        fur::writeImage(texture, file.string());
        writeBytes(out / "image" / (std::string("seed") + suffixes[i]),
                   std::string(1, char(i)) + readBytes(file));
    }
    fs::remove_all(scratch);
    std::printf("seeds written to %s\n", out.string().c_str());
    return 0;
}
