// glTF import: every case is written by the test itself into a temporary
// directory, either with tinygltf's writer or as hand-made JSON + binary.

#include <fur/base/error.hpp>
#include <fur/mesh/gltf_import.hpp>

#include "furtest/gltf_writer.hpp"
#include "furtest/test_meshes.hpp"
#include "furtest/test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::AllOf;
using testing::Contains;
using testing::HasSubstr;

using namespace furtest::gltf_constants;
using furtest::base64;
using furtest::Gltf;
using furtest::Storage;
using furtest::writeBytes;

void writeText(const std::string& path, const std::string& text)
{
    writeBytes(path, text.data(), text.size());
}

// Unit square in z = 0, counter-clockwise seen from +Z.
const std::vector<float> kQuad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
const std::vector<float> kQuadNormals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
const std::vector<float> kQuadUvs = {0, 0, 1, 0, 1, 1, 0, 1};
const std::vector<std::uint16_t> kQuadIndices = {0, 1, 2, 0, 2, 3};

json quadPrimitive(Gltf& g, bool normals = true, bool uvs = true)
{
    json p = {{"attributes", {{"POSITION", g.floats(kQuad, "VEC3", 3)}}},
              {"indices", g.indices(kQuadIndices, kUShort)}};
    if (normals)
        p["attributes"]["NORMAL"] = g.floats(kQuadNormals, "VEC3", 3);
    if (uvs)
        p["attributes"]["TEXCOORD_0"] = g.floats(kQuadUvs, "VEC2", 2);
    return p;
}

glm::vec3 corner(const fur::Mesh& m, std::size_t triangle, int c)
{
    return m.positions[m.indices[triangle * 3 + c]];
}

glm::vec3 faceNormal(const fur::Mesh& m, std::size_t t)
{
    return glm::normalize(glm::cross(corner(m, t, 1) - corner(m, t, 0), corner(m, t, 2) - corner(m, t, 0)));
}

// Front faces are counter-clockwise, so the winding's normal must agree with
// the vertex normals.
void expectWindingMatchesNormals(const fur::Mesh& m)
{
    for (std::size_t t = 0; t < m.triangleCount(); ++t)
        for (int c = 0; c < 3; ++c)
            EXPECT_GT(glm::dot(faceNormal(m, t), m.normals[m.indices[t * 3 + c]]), 0.99f) << "triangle " << t;
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float eps = 1e-5f)
{
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

class GltfImport : public testing::Test {
protected:
    void SetUp() override
    {
        const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string(info->test_suite_name()) + "_" + info->name();
        std::replace(name.begin(), name.end(), '/', '_');
        m_dir = fs::temp_directory_path() / ("fur_gltf_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    std::string file(const std::string& name) const { return (m_dir / name).string(); }

    // The import must fail with one fur::Error naming the file and the reason.
    void expectError(const std::string& path, const std::string& reason) const
    {
        try {
            fur::importGltf(path);
            ADD_FAILURE() << "no error for " << path;
        } catch (const fur::Error& e) {
            EXPECT_THAT(e.what(), AllOf(HasSubstr(fs::path(path).filename().string()), HasSubstr(reason)));
        }
    }

    fs::path m_dir;
};

tinygltf::Model quadModel()
{
    tinygltf::Model m;
    m.asset.version = "2.0";
    tinygltf::Buffer buffer;
    auto add = [&](const void* data, std::size_t size, int componentType, std::size_t count, int type) {
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buffer.data.size();
        v.byteLength = size;
        const auto* p = static_cast<const unsigned char*>(data);
        buffer.data.insert(buffer.data.end(), p, p + size);
        buffer.data.resize((buffer.data.size() + 3) / 4 * 4);
        m.bufferViews.push_back(v);
        tinygltf::Accessor a;
        a.bufferView = int(m.bufferViews.size()) - 1;
        a.componentType = componentType;
        a.count = count;
        a.type = type;
        m.accessors.push_back(a);
        return int(m.accessors.size()) - 1;
    };
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = add(kQuad.data(), kQuad.size() * 4, kFloat, 4, TINYGLTF_TYPE_VEC3);
    prim.attributes["NORMAL"] =
        add(kQuadNormals.data(), kQuadNormals.size() * 4, kFloat, 4, TINYGLTF_TYPE_VEC3);
    prim.attributes["TEXCOORD_0"] = add(kQuadUvs.data(), kQuadUvs.size() * 4, kFloat, 4, TINYGLTF_TYPE_VEC2);
    prim.indices = add(kQuadIndices.data(), kQuadIndices.size() * 2, kUShort, 6, TINYGLTF_TYPE_SCALAR);
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    m.buffers.push_back(buffer);
    m.meshes.emplace_back().primitives.push_back(prim);
    tinygltf::Node node;
    node.mesh = 0;
    node.translation = {5, 0, 0};
    m.nodes.push_back(node);
    m.scenes.emplace_back().nodes.push_back(0);
    m.defaultScene = 0;
    return m;
}

TEST_F(GltfImport, ReadsTinygltfWriterOutputEmbeddedExternalAndBinary)
{
    const tinygltf::Model model = quadModel();
    tinygltf::TinyGLTF writer;
    struct Case {
        const char* name;
        bool embed;
        bool binary;
    };
    for (const Case c : {Case{"embedded.gltf", true, false}, Case{"external.gltf", false, false},
                         Case{"binary.glb", false, true}}) {
        SCOPED_TRACE(c.name);
        ASSERT_TRUE(writer.WriteGltfSceneToFile(&model, file(c.name), true, c.embed, true, c.binary));
        if (std::string(c.name) == "external.gltf") {
            ASSERT_TRUE(fs::exists(file("external.bin")));
        }
        const fur::ImportedMesh im = fur::importGltf(file(c.name));
        EXPECT_EQ(im.mesh.vertexCount(), 4u);
        EXPECT_EQ(im.mesh.triangleCount(), 2u);
        EXPECT_EQ(im.primitiveCount, 1u);
        EXPECT_THAT(im.attributes,
                    testing::ElementsAre("POSITION", "NORMAL", "TEXCOORD_0", "TANGENT (generated)"));
        EXPECT_EQ(im.warnings, std::vector<std::string>{});
        EXPECT_FALSE(im.mesh.hasLengthFactors());
        const fur::Bounds b = im.mesh.bounds();
        EXPECT_EQ(b.min, glm::dvec3(5, 0, 0));
        EXPECT_EQ(b.max, glm::dvec3(6, 1, 0));
        expectWindingMatchesNormals(im.mesh);
        // UVs travel with their positions.
        for (std::size_t i = 0; i < 4; ++i)
            EXPECT_EQ(im.mesh.uvs[i], glm::vec2(im.mesh.positions[i].x - 5.0f, im.mesh.positions[i].y));
    }
}

class GltfIndexType : public GltfImport, public testing::WithParamInterface<int> {};

TEST_P(GltfIndexType, ReadsIndicesOfEveryWidth)
{
    Gltf g;
    json p = quadPrimitive(g);
    const std::vector<unsigned> order = {3, 0, 2, 2, 0, 1}; // the quad again, other corners first
    if (GetParam() == kUByte)
        p["indices"] = g.indices(std::vector<std::uint8_t>(order.begin(), order.end()), kUByte);
    else if (GetParam() == kUShort)
        p["indices"] = g.indices(std::vector<std::uint16_t>(order.begin(), order.end()), kUShort);
    else
        p["indices"] = g.indices(std::vector<std::uint32_t>(order.begin(), order.end()), kUInt);
    g.meshNode(p);
    const fur::ImportedMesh im = fur::importGltf(g.write(file("indices.gltf")));
    ASSERT_EQ(im.mesh.triangleCount(), 2u);
    for (std::size_t k = 0; k < 6; ++k)
        EXPECT_EQ(im.mesh.positions[im.mesh.indices[k]],
                  glm::vec3(kQuad[order[k] * 3], kQuad[order[k] * 3 + 1], kQuad[order[k] * 3 + 2]));
    expectWindingMatchesNormals(im.mesh);
}

INSTANTIATE_TEST_SUITE_P(Widths, GltfIndexType, testing::Values(kUByte, kUShort, kUInt));

TEST_F(GltfImport, ReadsNonIndexedTriangles)
{
    Gltf g;
    const std::vector<float> soup = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0};
    g.meshNode({{"attributes", {{"POSITION", g.floats(soup, "VEC3", 3)}}}});
    const fur::ImportedMesh im = fur::importGltf(g.write(file("soup.glb"), Storage::Glb));
    EXPECT_EQ(im.mesh.vertexCount(), 6u);
    ASSERT_EQ(im.mesh.triangleCount(), 2u);
    for (std::size_t k = 0; k < 6; ++k)
        EXPECT_EQ(im.mesh.positions[im.mesh.indices[k]],
                  glm::vec3(soup[k * 3], soup[k * 3 + 1], soup[k * 3 + 2]));
}

TEST_F(GltfImport, ConvertsStripsAndFansKeepingTheWinding)
{
    Gltf g;
    const std::vector<float> strip = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}; // zig-zag up the y axis
    g.meshNode({{"attributes", {{"POSITION", g.floats(strip, "VEC3", 3)}}}, {"mode", kStrip}});
    const std::vector<float> fan = {0, 0, 5, 1, 0, 5, 1, 1, 5, 0, 1, 5, -1, 1, 5, -1, 0, 5};
    g.meshNode({{"attributes", {{"POSITION", g.floats(fan, "VEC3", 3)}}},
                {"indices", g.indices(std::vector<std::uint8_t>{0, 1, 2, 3, 4, 5}, kUByte)},
                {"mode", kFan}});
    const fur::ImportedMesh im = fur::importGltf(g.write(file("strips.gltf"), Storage::External));
    EXPECT_EQ(im.primitiveCount, 2u);
    ASSERT_EQ(im.mesh.triangleCount(), 3u + 4u);
    for (std::size_t t = 0; t < im.mesh.triangleCount(); ++t)
        expectNear(faceNormal(im.mesh, t), {0, 0, 1});
    expectWindingMatchesNormals(im.mesh); // generated normals: +Z everywhere
    // Every fan triangle has the hub as a corner.
    for (std::size_t t = 3; t < 7; ++t)
        EXPECT_EQ(corner(im.mesh, t, 2), glm::vec3(0, 0, 5));
}

TEST_F(GltfImport, DecodesQuantizedAttributes)
{
    Gltf g;
    // KHR_mesh_quantization: short positions scaled back by the node, byte
    // normals and unsigned byte UVs normalised, 4-byte aligned strides.
    const std::vector<std::int16_t> pos = {0, 0, 0, 0, 100, 0, 0, 0, 100, 100, 0, 0, -200, 100, 0, 0};
    const std::vector<std::int8_t> nrm = {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0};
    const std::vector<std::uint8_t> uv = {0, 0, 7, 7, 255, 0, 7, 7, 255, 255, 7, 7, 51, 255, 7, 7};
    g.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    g.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    const json p = {{"attributes",
                     {{"POSITION", g.accessor(g.view(pos, 8), kShort, 4, "VEC3")},
                      {"NORMAL", g.accessor(g.view(nrm, 4), kByte, 4, "VEC3", true)},
                      {"TEXCOORD_0", g.accessor(g.view(uv, 4), kUByte, 4, "VEC2", true)}}},
                    {"indices", g.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort)}};
    g.meshNode(p, {{"scale", {0.01, 0.01, 0.01}}});
    const fur::ImportedMesh im = fur::importGltf(g.write(file("quantized.glb"), Storage::Glb));
    ASSERT_EQ(im.mesh.vertexCount(), 4u);
    const glm::vec3 expectPos[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-2, 1, 0}};
    const glm::vec2 expectUv[] = {{0, 0}, {1, 0}, {1, 1}, {0.2f, 1}};
    for (std::size_t i = 0; i < 4; ++i) {
        expectNear(im.mesh.positions[i], expectPos[i]);
        expectNear(im.mesh.normals[i], {0, 0, 1});
        EXPECT_NEAR(im.mesh.uvs[i].x, expectUv[i].x, 1e-6f);
        EXPECT_NEAR(im.mesh.uvs[i].y, expectUv[i].y, 1e-6f);
    }
}

TEST_F(GltfImport, AppliesSparseAccessors)
{
    Gltf g;
    json p = quadPrimitive(g);
    // Corner 2 of the quad moved to (3, 4, 0) by a sparse substitution.
    json& position = g.doc["accessors"][p["attributes"]["POSITION"].get<int>()];
    position["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", g.view(std::vector<std::uint16_t>{2, 0})}, {"componentType", kUShort}}},
        {"values", {{"bufferView", g.view(std::vector<float>{3, 4, 0})}}}};
    // A sparse accessor without a bufferView: zeros except where substituted.
    const int uvs = g.accessor(-1, kFloat, 4, "VEC2");
    g.doc["accessors"][uvs].erase("bufferView");
    g.doc["accessors"][uvs]["sparse"] = {
        {"count", 2},
        {"indices",
         {{"bufferView", g.view(std::vector<std::uint8_t>{1, 3, 0, 0})}, {"componentType", kUByte}}},
        {"values", {{"bufferView", g.view(std::vector<float>{0.5f, 0.25f, 0.75f, 1.0f})}}}};
    p["attributes"]["TEXCOORD_0"] = uvs;
    g.meshNode(p);
    const fur::ImportedMesh im = fur::importGltf(g.write(file("sparse.gltf")));
    ASSERT_EQ(im.mesh.vertexCount(), 4u);
    EXPECT_EQ(im.mesh.positions[2], glm::vec3(3, 4, 0));
    EXPECT_EQ(im.mesh.positions[3], glm::vec3(0, 1, 0));
    EXPECT_EQ(im.mesh.uvs[0], glm::vec2(0, 0));
    EXPECT_EQ(im.mesh.uvs[1], glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(im.mesh.uvs[3], glm::vec2(0.75f, 1.0f));
}

TEST_F(GltfImport, FlattensNestedNodeTransforms)
{
    Gltf g;
    // A slanted triangle whose normal (1, 1, 0)/sqrt2 shows whether the
    // inverse transpose is used under non-uniform scale.
    const std::vector<float> tri = {1, 0, 0, 0, 1, 0, 1, 0, 1};
    const float s = 1.0f / std::sqrt(2.0f);
    const std::vector<float> nrm = {s, s, 0, s, s, 0, s, s, 0};
    const int mesh = g.push(
        "meshes", {{"primitives",
                    {{{"attributes",
                       {{"POSITION", g.floats(tri, "VEC3", 3)}, {"NORMAL", g.floats(nrm, "VEC3", 3)}}}}}}});
    const double h = std::sqrt(0.5);
    // root: translate (10, 0, 0), rotate 90 degrees about Z; child: scale x by 2;
    // grandchild: matrix translating by (0, 0, 3).
    g.doc["nodes"] = {{{"children", {1}}, {"translation", {10, 0, 0}}, {"rotation", {0, 0, h, h}}},
                      {{"children", {2}}, {"scale", {2, 1, 1}}},
                      {{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 3, 1}}}};
    g.doc["scenes"] = {{{"nodes", {0}}}};
    const fur::ImportedMesh im = fur::importGltf(g.write(file("nested.gltf")));
    ASSERT_EQ(im.mesh.vertexCount(), 3u);
    // p -> scale x2 -> rotate (x, y) -> (-y, x) -> +10 in x; z + 3.
    expectNear(im.mesh.positions[0], {10, 2, 3});
    expectNear(im.mesh.positions[1], {9, 0, 3});
    expectNear(im.mesh.positions[2], {10, 2, 4});
    const fur::Bounds b = im.mesh.bounds();
    EXPECT_NEAR(b.min.x, 9, 1e-6);
    EXPECT_NEAR(b.max.y, 2, 1e-6);
    EXPECT_NEAR(b.max.z, 4, 1e-6);
    // Normal: inverse transpose of scale (2,1,1) gives (0.5, 1, 0), then rotated.
    const glm::vec3 n = glm::normalize(glm::vec3(-1, 0.5f, 0));
    for (const glm::vec3& normal : im.mesh.normals)
        expectNear(normal, n);
    expectWindingMatchesNormals(im.mesh);
}

TEST_F(GltfImport, MirroredTransformKeepsFrontFacesFront)
{
    Gltf g;
    g.meshNode(quadPrimitive(g), {{"scale", {-1, 1, 1}}});
    g.meshNode(quadPrimitive(g), {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, 0, 0, 0, 0, 1}}});
    const fur::ImportedMesh im = fur::importGltf(g.write(file("mirror.gltf")));
    ASSERT_EQ(im.mesh.triangleCount(), 4u);
    EXPECT_EQ(im.mesh.bounds().min, glm::dvec3(-1, 0, 0));
    expectWindingMatchesNormals(im.mesh);
    for (std::size_t i = 4; i < 8; ++i)
        expectNear(im.mesh.normals[i], {0, 0, -1}); // the z mirror turns the quad over
}

TEST_F(GltfImport, GeneratesMissingNormals)
{
    Gltf g;
    g.meshNode(quadPrimitive(g, false, true));
    const fur::ImportedMesh im = fur::importGltf(g.write(file("nonormals.gltf")));
    EXPECT_THAT(im.attributes, Contains("NORMAL (generated)"));
    ASSERT_EQ(im.mesh.normals.size(), 4u);
    for (const glm::vec3& n : im.mesh.normals) {
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        expectNear(n, {0, 0, 1});
    }
}

TEST_F(GltfImport, GeneratesMissingUvsWithAWarning)
{
    Gltf g;
    g.meshNode(quadPrimitive(g, true, false));
    const fur::ImportedMesh im = fur::importGltf(g.write(file("nouvs.gltf")));
    EXPECT_THAT(im.attributes, Contains("TEXCOORD_0 (generated)"));
    EXPECT_THAT(im.warnings, Contains(AllOf(HasSubstr("TEXCOORD_0"), HasSubstr("generated"))));
    ASSERT_EQ(im.mesh.uvs.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) // box projection of a unit z-facing quad: uv = xy
        EXPECT_EQ(im.mesh.uvs[i], glm::vec2(im.mesh.positions[i].x, im.mesh.positions[i].y));
}

TEST_F(GltfImport, GeneratesUvsOnlyForPrimitivesLackingThem)
{
    Gltf g;
    json withUvs = quadPrimitive(g, true, false);
    withUvs["attributes"]["TEXCOORD_0"] = g.floats(std::vector<float>(8, 0.5f), "VEC2", 2);
    g.meshNode(withUvs, {{"scale", {2, 2, 2}}});
    g.meshNode(quadPrimitive(g, true, false));
    const fur::ImportedMesh im = fur::importGltf(g.write(file("someuvs.gltf")));
    EXPECT_THAT(im.attributes, Contains(HasSubstr("generated for 1 of 2 primitives")));
    EXPECT_THAT(im.warnings, Contains(HasSubstr("TEXCOORD_0 missing in 1 of 2 primitives")));
    ASSERT_EQ(im.mesh.vertexCount(), 8u);
    for (std::size_t i = 0; i < 4; ++i) // the file's UVs kept
        EXPECT_EQ(im.mesh.uvs[i], glm::vec2(0.5f, 0.5f));
    for (std::size_t i = 4; i < 8; ++i) // generated, scaled by the whole mesh's bounds (0..2)
        EXPECT_EQ(im.mesh.uvs[i], glm::vec2(im.mesh.positions[i].x / 2, im.mesh.positions[i].y / 2));
}

TEST_F(GltfImport, UsesColourRedChannelAsLength)
{
    Gltf g;
    json p = quadPrimitive(g);
    const std::vector<std::uint8_t> rgba = {255, 0, 0, 255, 51, 255, 255, 255, 0, 9, 9, 9, 102, 0, 0, 0};
    p["attributes"]["COLOR_0"] = g.accessor(g.view(rgba), kUByte, 4, "VEC4", true);
    g.meshNode(p);
    const fur::ImportedMesh im = fur::importGltf(g.write(file("colour.gltf")));
    EXPECT_THAT(im.attributes, Contains("COLOR_0 as length"));
    ASSERT_EQ(im.mesh.lengthFactors.size(), 4u);
    EXPECT_FLOAT_EQ(im.mesh.lengthFactors[0], 1.0f);
    EXPECT_FLOAT_EQ(im.mesh.lengthFactors[1], 0.2f);
    EXPECT_FLOAT_EQ(im.mesh.lengthFactors[2], 0.0f);
    EXPECT_FLOAT_EQ(im.mesh.lengthFactors[3], 0.4f);
}

TEST_F(GltfImport, FurLengthWinsOverColourAndMissingLengthIsOne)
{
    Gltf g;
    json p = quadPrimitive(g);
    p["attributes"]["COLOR_0"] = g.floats(std::vector<float>(12, 0.5f), "VEC3", 3);
    p["attributes"]["_FURLENGTH"] = g.floats({0.0f, 0.5f, 2.0f, 1.5f}, "SCALAR", 1);
    g.meshNode(p);
    g.meshNode(quadPrimitive(g), {{"translation", {0, 0, 1}}});
    const fur::ImportedMesh im = fur::importGltf(g.write(file("furlength.glb"), Storage::Glb));
    EXPECT_THAT(im.attributes, Contains("_FURLENGTH as length"));
    EXPECT_THAT(im.attributes, testing::Not(Contains("COLOR_0 as length")));
    EXPECT_THAT(im.warnings, Contains(HasSubstr("length factor is 1.0")));
    ASSERT_EQ(im.mesh.lengthFactors.size(), 8u);
    const std::vector<float> expected = {0.0f, 0.5f, 2.0f, 1.5f, 1, 1, 1, 1};
    EXPECT_EQ(im.mesh.lengthFactors, expected);
}

TEST_F(GltfImport, SkipsPointsAndLinesWithAWarning)
{
    Gltf g;
    g.meshNode(quadPrimitive(g));
    const std::vector<float> pts = {0, 0, 0, 1, 1, 1};
    g.meshNode({{"attributes", {{"POSITION", g.floats(pts, "VEC3", 3)}}}, {"mode", kPoints}});
    g.meshNode({{"attributes", {{"POSITION", g.floats(pts, "VEC3", 3)}}}, {"mode", kLines}});
    const fur::ImportedMesh im = fur::importGltf(g.write(file("points.gltf")));
    EXPECT_EQ(im.primitiveCount, 1u);
    EXPECT_EQ(im.mesh.vertexCount(), 4u);
    EXPECT_THAT(im.warnings, Contains(AllOf(HasSubstr("skipped 2 point/line"), HasSubstr("mesh 1"))));
}

TEST_F(GltfImport, WarnsAboutWhatItDropsOrRepairs)
{
    Gltf g;
    json p = quadPrimitive(g, false);
    p["attributes"]["NORMAL"] = g.floats({0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1}, "VEC3", 3); // one zero normal
    p["attributes"]["_FURLENGTH"] = g.floats({1, -2, 1, 1}, "SCALAR", 1);
    p["targets"] = {{{"POSITION", 0}}};
    g.meshNode(p);
    g.meshNode(quadPrimitive(g), {{"scale", {1, 0, 1}}}); // hidden by zero scale
    const fur::ImportedMesh im = fur::importGltf(g.write(file("repairs.gltf")));
    EXPECT_EQ(im.primitiveCount, 1u);
    EXPECT_THAT(im.warnings, Contains(HasSubstr("singular transform")));
    EXPECT_THAT(im.warnings, Contains(HasSubstr("1 negative length factors clamped to 0")));
    EXPECT_THAT(im.warnings, Contains(HasSubstr("1 zero-length or degenerate normals replaced")));
    ASSERT_EQ(im.mesh.vertexCount(), 4u);
    EXPECT_EQ(im.mesh.lengthFactors[1], 0.0f);
    expectNear(im.mesh.normals[1], {0, 0, 1});
}

TEST_F(GltfImport, BrokenImagesDoNotStopTheGeometry)
{
    Gltf g;
    json p = quadPrimitive(g);
    p["material"] = 0;
    g.meshNode(p);
    writeText(file("empty.png"), "");
    writeText(file("garbage.png"), "this is not a PNG");
    g.doc["images"] = {{{"uri", "missing.png"}},
                       {{"uri", "empty.png"}},
                       {{"uri", "garbage.png"}},
                       {{"uri", "data:image/png;base64,!!!!"}},
                       {{"bufferView", 99}, {"mimeType", "image/png"}}};
    g.doc["textures"] = {{{"source", 0}}, {{"source", 4}}};
    g.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}}};
    for (const Storage storage : {Storage::Embedded, Storage::Glb}) {
        const std::string name = storage == Storage::Glb ? "textured.glb" : "textured.gltf";
        const fur::ImportedMesh im = fur::importGltf(g.write(file(name), storage));
        EXPECT_EQ(im.mesh.triangleCount(), 2u);
    }
}

TEST_F(GltfImport, PicksTheDefaultSceneOrEveryRootNode)
{
    Gltf g;
    const json p = quadPrimitive(g);
    const int mesh = g.push("meshes", {{"primitives", json::array({p})}});
    g.doc["nodes"] = {
        {{"mesh", mesh}}, {{"mesh", mesh}, {"translation", {0, 0, 7}}, {"children", {2}}}, {{"mesh", mesh}}};
    g.doc["scenes"] = {{{"nodes", {0}}}, {{"nodes", {1}}}};
    g.doc["scene"] = 1;
    fur::ImportedMesh im = fur::importGltf(g.write(file("scenes.gltf")));
    EXPECT_EQ(im.primitiveCount, 2u); // node 1 and its child, both at z = 7
    EXPECT_EQ(im.mesh.bounds().min.z, 7.0);
    g.doc.erase("scene");
    g.doc.erase("scenes");
    im = fur::importGltf(g.write(file("noscene.gltf")));
    EXPECT_EQ(im.primitiveCount, 3u); // roots 0 and 1, and 1's child
}

// ---- bad files: one clear error naming the file and the reason ----

TEST_F(GltfImport, RejectsMissingFiles)
{
    expectError(file("nothere.gltf"), "file not found");
    Gltf g;
    g.meshNode(quadPrimitive(g));
    g.write(file("lostbin.gltf"), Storage::External);
    fs::remove(file("lostbin.bin"));
    expectError(file("lostbin.gltf"), "lostbin.bin");
}

TEST_F(GltfImport, RejectsTruncatedGlb)
{
    Gltf g;
    g.meshNode(quadPrimitive(g));
    g.write(file("whole.glb"), Storage::Glb);
    const auto size = fs::file_size(file("whole.glb"));
    fs::copy_file(file("whole.glb"), file("cut.glb"));
    fs::resize_file(file("cut.glb"), size * 2 / 3);
    expectError(file("cut.glb"), "truncated GLB");
    fs::resize_file(file("cut.glb"), 8);
    expectError(file("cut.glb"), "truncated GLB");
}

TEST_F(GltfImport, RejectsBadJson)
{
    writeText(file("bad.gltf"), "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [");
    expectError(file("bad.gltf"), "bad JSON");
    writeText(file("deep.gltf"), std::string(100000, '[') + std::string(100000, ']'));
    expectError(file("deep.gltf"), "nested deeper");
    writeText(file("old.gltf"), R"({"asset": {"version": "1.0"}})");
    expectError(file("old.gltf"), "version");
}

TEST_F(GltfImport, RejectsOutOfRangeIndices)
{
    struct Case {
        const char* name;
        void (*breakIt)(json&);
        const char* reason;
    };
    const Case cases[] = {
        {"buffer.gltf", [](json& d) { d["bufferViews"][0]["buffer"] = 5; },
         "buffer 5, which is out of range"},
        {"view.gltf", [](json& d) { d["accessors"][0]["bufferView"] = 7; }, "bufferView 7 is out of range"},
        {"accessor.gltf", [](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 42; },
         "accessor 42"},
        {"mesh.gltf", [](json& d) { d["nodes"][0]["mesh"] = 3; }, "mesh 3 is out of range"},
        {"node.gltf", [](json& d) { d["scenes"][0]["nodes"] = {9}; }, "node 9 is out of range"},
        {"scene.gltf", [](json& d) { d["scene"] = 2; }, "scene 2 is out of range"},
        {"cycle.gltf", [](json& d) { d["nodes"][0]["children"] = {0}; }, "reached twice"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Gltf g;
        g.meshNode(quadPrimitive(g));
        c.breakIt(g.doc);
        expectError(g.write(file(c.name)), c.reason);
    }
}

TEST_F(GltfImport, RejectsAccessorsReadingPastTheirBuffer)
{
    Gltf g;
    g.meshNode(quadPrimitive(g));
    g.doc["accessors"][0]["count"] = 5; // one vertex more than the view holds
    expectError(g.write(file("pastview.gltf")), "reads past the end of bufferView 0");
    g.doc["accessors"][0]["count"] = 4;
    g.doc["accessors"][0]["byteOffset"] = 4;
    expectError(g.write(file("offset.gltf")), "reads past the end");
    g.doc["accessors"][0].erase("byteOffset");
    g.doc["bufferViews"][0]["byteLength"] = 4096;
    expectError(g.write(file("pastbuffer.gltf")), "reaches past the end of buffer 0");
}

TEST_F(GltfImport, RejectsStrideSmallerThanTheElement)
{
    Gltf g;
    g.meshNode(quadPrimitive(g));
    g.doc["bufferViews"][0]["byteStride"] = 8; // VEC3 float is 12 bytes
    expectError(g.write(file("stride.gltf")), "smaller than the element size 12");
}

TEST_F(GltfImport, RejectsIndicesBeyondTheVertexCount)
{
    Gltf g;
    json p = quadPrimitive(g);
    p["indices"] = g.indices(std::vector<std::uint16_t>{0, 1, 4}, kUShort);
    g.meshNode(p);
    expectError(g.write(file("index.gltf")), "index value 4 at position 2 is beyond the vertex count 4");
    g.doc["meshes"][0]["primitives"][0].erase("indices");
    const json sparse = {
        {"count", 1},
        {"indices", {{"bufferView", g.view(std::vector<std::uint32_t>{4})}, {"componentType", kUInt}}},
        {"values", {{"bufferView", g.view(std::vector<float>{0, 0, 0})}}}};
    g.doc["accessors"][0]["sparse"] = sparse;
    expectError(g.write(file("sparse.gltf")), "sparse index 4");
}

TEST_F(GltfImport, RejectsNonFinitePositions)
{
    for (const float bad :
         {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
        Gltf g;
        std::vector<float> pos = kQuad;
        pos[4] = bad;
        g.meshNode({{"attributes", {{"POSITION", g.floats(pos, "VEC3", 3)}}},
                    {"indices", g.indices(kQuadIndices, kUShort)}});
        expectError(g.write(file("nan.glb"), Storage::Glb), "element 1 component 1 is not finite");
    }
}

TEST_F(GltfImport, RejectsFilesWithoutTriangles)
{
    Gltf g;
    g.write(file("empty.gltf"));
    expectError(file("empty.gltf"), "no triangles");
    g.meshNode({{"attributes", {{"POSITION", g.floats({0, 0, 0, 1, 0, 0}, "VEC3", 3)}}}, {"mode", kLines}});
    expectError(g.write(file("lines.gltf")), "no triangles to import (only points and lines)");
}

TEST_F(GltfImport, RejectsAbsurdCountsBeforeAllocating)
{
    Gltf g;
    g.meshNode(quadPrimitive(g));
    for (const std::uint64_t count :
         {std::uint64_t(4000000000u), std::uint64_t(1) << 62, ~std::uint64_t(0)}) {
        SCOPED_TRACE(count);
        g.doc["accessors"][0]["count"] = count; // far more than the 48 bytes there
        expectError(g.write(file("huge.gltf")), "reads past the end");
    }
    // Without a bufferView no buffer bounds the count, so a ceiling does.
    g.doc["accessors"][0]["count"] = 3000000000u;
    g.doc["accessors"][0].erase("bufferView");
    expectError(g.write(file("hugezeros.gltf")), "too large for an accessor without a bufferView");
    g.doc["accessors"][0]["count"] = 4;
    g.doc["accessors"][0]["sparse"] = {{"count", 2000000000},
                                       {"indices", {{"bufferView", 0}, {"componentType", kUInt}}},
                                       {"values", {{"bufferView", 0}}}};
    expectError(g.write(file("hugesparse.gltf")), "sparse count 2000000000");
}

TEST_F(GltfImport, RejectsMismatchedAttributesAndUnsupportedData)
{
    Gltf g;
    json p = quadPrimitive(g);
    p["attributes"]["TEXCOORD_0"] = g.floats({0, 0, 1, 1}, "VEC2", 2);
    g.meshNode(p);
    expectError(g.write(file("counts.gltf")), "TEXCOORD_0 has 2 elements but POSITION has 4");
    g.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 0;
    expectError(g.write(file("type.gltf")), "type VEC3 is not allowed here (need VEC2)");
    g.doc["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0");
    g.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    expectError(g.write(file("draco.gltf")), "KHR_draco_mesh_compression, which is not supported");
}

} // namespace

TEST(GltfImportScenes, SaysWhichSceneIsDrawnAndThatItsCamerasAndLightsAreNot)
{
    furtest::TempDir dir;
    const std::string path = furtest::writeTowerOnGround(dir.file("scene.gltf"));
    EXPECT_TRUE(fur::importGltf(path).warnings.empty()) << "one scene, no camera, no light: nothing to say";
    // Two scenes, the second the default (the ground alone), a camera and a
    // punctual light.
    nlohmann::json doc = nlohmann::json::parse(furtest::readFile(path));
    doc["scenes"].push_back({{"name", "Ground only"}, {"nodes", {1}}});
    doc["scene"] = 1;
    doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}};
    doc["extensionsUsed"] = {"KHR_lights_punctual"};
    doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}}};
    {
        std::ofstream out(path);
        out << doc.dump();
    }
    const fur::ImportedMesh im = fur::importGltf(path);
    ASSERT_EQ(im.mesh.parts.size(), 1u) << "the default scene's nodes only";
    EXPECT_EQ(im.mesh.parts[0].node, "Ground");
    const std::string all = testing::PrintToString(im.warnings);
    EXPECT_THAT(all, HasSubstr("the file has 2 scenes: the default scene 1 'Ground only' is drawn"));
    EXPECT_THAT(all, HasSubstr("1 camera(s) in the file are not used"));
    EXPECT_THAT(all, HasSubstr("1 light(s) (KHR_lights_punctual) in the file are not used"));
}
