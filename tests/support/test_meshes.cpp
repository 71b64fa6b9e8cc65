#include "furtest/test_meshes.hpp"
#include "furtest/gltf_writer.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <fur/image/image_io.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace furtest {
namespace {

constexpr double kPi = 3.14159265358979323846;

double smoothstep(double a, double b, double x)
{
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Four joint indices per vertex in the given component type.
int jointAccessor(Gltf& g, const std::vector<int>& joints, int component)
{
    const std::size_t count = joints.size() / 4;
    if (component == kUByte) {
        std::vector<std::uint8_t> v(joints.begin(), joints.end());
        return g.accessor(g.view(v), kUByte, count, "VEC4");
    }
    if (component == kUShort) {
        std::vector<std::uint16_t> v(joints.begin(), joints.end());
        return g.accessor(g.view(v), kUShort, count, "VEC4");
    }
    std::vector<float> v(joints.begin(), joints.end());
    return g.accessor(g.view(v), kFloat, count, "VEC4");
}

// Four weights per vertex: float, or normalised integers whose four values
// sum to exactly the maximum (the largest absorbs the rounding).
int weightAccessor(Gltf& g, const std::vector<double>& weights, int component)
{
    const std::size_t count = weights.size() / 4;
    if (component == kFloat) {
        std::vector<float> v(weights.begin(), weights.end());
        return g.floats(v, "VEC4", 4);
    }
    const double max = component == kUByte ? 255.0 : 65535.0;
    std::vector<std::uint32_t> q(weights.size());
    for (std::size_t i = 0; i < count; ++i) {
        std::uint32_t sum = 0;
        std::size_t largest = i * 4;
        for (std::size_t k = i * 4; k < i * 4 + 4; ++k) {
            q[k] = std::uint32_t(std::lround(weights[k] * max));
            sum += q[k];
            if (weights[k] > weights[largest])
                largest = k;
        }
        if (sum > 0)
            q[largest] = q[largest] + std::uint32_t(max) - sum;
    }
    if (component == kUByte) {
        std::vector<std::uint8_t> v(q.begin(), q.end());
        return g.accessor(g.view(v), kUByte, count, "VEC4", true);
    }
    std::vector<std::uint16_t> v(q.begin(), q.end());
    return g.accessor(g.view(v), kUShort, count, "VEC4", true);
}

json channel(int sampler, int node, const char* path)
{
    return {{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}};
}

json sampler(int input, int output, const char* interpolation)
{
    return {{"input", input}, {"output", output}, {"interpolation", interpolation}};
}

} // namespace

std::string writeBendingCylinder(const std::string& path, const CylinderOptions& o)
{
    Gltf g;
    const int segments = 16, rings = 17;
    const double radius = 0.25;
    std::vector<float> positions, normals, uvs;
    std::vector<int> joints0, joints1;
    std::vector<double> weights0, weights1;
    const int root = o.extraJoints, elbow = o.extraJoints + 1; // joint indices in the skin
    for (int j = 0; j < rings; ++j) {
        const double y = 2.0 * j / (rings - 1);
        const double w1 = smoothstep(0.75, 1.25, y);
        for (int i = 0; i <= segments; ++i) {
            const double theta = 2.0 * kPi * i / segments;
            positions.insert(positions.end(),
                             {float(radius * std::sin(theta)), float(y), float(radius * std::cos(theta))});
            normals.insert(normals.end(), {float(std::sin(theta)), 0.0f, float(std::cos(theta))});
            uvs.insert(uvs.end(), {float(i) / segments, float(j) / (rings - 1)});
            if (o.secondSet) {
                joints0.insert(joints0.end(), {root, 0, 0, 0});
                weights0.insert(weights0.end(), {1.0 - w1, 0.0, 0.0, 0.0});
                joints1.insert(joints1.end(), {elbow, 0, 0, 0});
                weights1.insert(weights1.end(), {w1, 0.0, 0.0, 0.0});
            } else {
                // A joint of weight 0 is joint 0, as glTF asks.
                joints0.insert(joints0.end(), {w1 < 1.0 ? root : 0, w1 > 0.0 ? elbow : 0, 0, 0});
                weights0.insert(weights0.end(), {1.0 - w1, w1, 0.0, 0.0});
            }
        }
    }
    std::vector<std::uint16_t> indices;
    const int columns = segments + 1;
    for (int j = 0; j + 1 < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            const auto at = [&](int ii, int jj) { return std::uint16_t(jj * columns + ii); };
            indices.insert(indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                           at(i + 1, j + 1), at(i, j + 1)});
        }
    json primitive = {{"attributes",
                       {{"POSITION", g.floats(positions, "VEC3", 3)},
                        {"NORMAL", g.floats(normals, "VEC3", 3)},
                        {"TEXCOORD_0", g.floats(uvs, "VEC2", 2)},
                        {"JOINTS_0", jointAccessor(g, joints0, o.jointComponent)},
                        {"WEIGHTS_0", weightAccessor(g, weights0, o.weightComponent)}}},
                      {"indices", g.indices(indices, kUShort)}};
    if (o.secondSet) {
        primitive["attributes"]["JOINTS_1"] = jointAccessor(g, joints1, o.jointComponent);
        primitive["attributes"]["WEIGHTS_1"] = weightAccessor(g, weights1, o.weightComponent);
    }
    g.push("meshes", {{"name", "Tube"}, {"primitives", json::array({primitive})}});

    // Nodes: 0 Armature, 1 Root, 2 Elbow, 3 Body, then the spare joints.
    // Strict: the Body a root without a transform, as the glTF validator
    // wants it; else a child of the Armature with the transform to ignore.
    json armatureChildren = o.strict ? json{1} : json{1, 3};
    for (int e = 0; e < o.extraJoints; ++e)
        armatureChildren.push_back(4 + e);
    g.push("nodes", {{"name", "Armature"}, {"children", armatureChildren}});
    g.push("nodes", {{"name", "Root"}, {"children", {2}}});
    g.push("nodes", {{"name", "Elbow"}, {"translation", {0.0, 1.0, 0.0}}});
    const double h = std::sqrt(0.5);
    json body = {{"name", "Body"}, {"mesh", 0}, {"skin", 0}};
    if (!o.strict) {
        body["scale"] = {0.0254, 0.0254, 0.0254};
        body["rotation"] = {h, 0.0, 0.0, h};
    }
    g.push("nodes", body);
    json skinJoints = json::array();
    std::vector<float> inverseBind;
    const std::vector<float> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    for (int e = 0; e < o.extraJoints; ++e) {
        g.push("nodes", {{"name", "Spare " + std::to_string(e)}, {"translation", {0.0, 0.01 * e, 0.0}}});
        skinJoints.push_back(4 + e);
        inverseBind.insert(inverseBind.end(), identity.begin(), identity.end());
    }
    skinJoints.push_back(1);
    skinJoints.push_back(2);
    inverseBind.insert(inverseBind.end(), identity.begin(), identity.end());
    inverseBind.insert(inverseBind.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1});
    g.push("skins", {{"name", "Rig"},
                     {"joints", skinJoints},
                     {"inverseBindMatrices", g.floats(inverseBind, "MAT4", 16)}});
    json sceneNodes = o.strict ? json{0, 3} : json{0};
    if (o.platform) {
        const std::vector<float> square = {-20, -0.1f, -20, -20, -0.1f, 20, 20, -0.1f, 20, 20, -0.1f, -20};
        const std::vector<float> up = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
        const std::vector<float> squareUvs = {0, 0, 0, 1, 1, 1, 1, 0};
        json base = {{"attributes",
                      {{"POSITION", g.floats(square, "VEC3", 3)},
                       {"NORMAL", g.floats(up, "VEC3", 3)},
                       {"TEXCOORD_0", g.floats(squareUvs, "VEC2", 2)}}},
                     {"indices", g.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort)}};
        const int baseMesh = g.push("meshes", {{"name", "Base"}, {"primitives", json::array({base})}});
        sceneNodes.push_back(g.push("nodes", {{"name", "Platform"}, {"mesh", baseMesh}}));
    }
    g.doc["scene"] = 0;
    g.doc["scenes"] = json::array({{{"nodes", sceneNodes}}});

    const float s45 = float(std::sin(kPi / 4)), c45 = float(std::cos(kPi / 4));
    const float s15 = float(std::sin(kPi / 12)), c15 = float(std::cos(kPi / 12));
    const int bendTimes = g.floats({0, 1, 2}, "SCALAR", 1);
    const int bendValues = g.floats({0, 0, 0, 1, 0, 0, s45, c45, 0, 0, 0, 1}, "VEC4", 4);
    g.push("animations", {{"name", "Bend"},
                          {"samplers", json::array({sampler(bendTimes, bendValues, "LINEAR")})},
                          {"channels", json::array({channel(0, 2, "rotation")})}});
    const int swayTimes = g.floats({0, 1}, "SCALAR", 1);
    const int swayValues = g.floats({0, 0, 0.2f, 0, 0, 0, 0,   1,   0, 0, 0.2f, 0, //
                                     0, 0, 0.2f, 0, 0, 0, s15, c15, 0, 0, 0.2f, 0},
                                    "VEC4", 4);
    g.push("animations", {{"name", "Sway"},
                          {"samplers", json::array({sampler(swayTimes, swayValues, "CUBICSPLINE")})},
                          {"channels", json::array({channel(0, 1, "rotation")})}});
    const int hopTimes = g.floats({0, 0.5f, 1}, "SCALAR", 1);
    const int hopValues = g.floats({0, 0, 0, 0, 0.5f, 0, 0, 0, 0}, "VEC3", 3);
    g.push("animations", {{"name", "Hop"},
                          {"samplers", json::array({sampler(hopTimes, hopValues, "STEP")})},
                          {"channels", json::array({channel(0, 1, "translation")})}});
    return g.write(path);
}

std::string writeMorphingPlane(const std::string& path)
{
    Gltf g;
    const int n = 17;
    const double bumpRadius = 0.35, bumpHeight = 0.4;
    std::vector<float> positions, normals, uvs;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = -1.0 + 2.0 * i / (n - 1), z = -1.0 + 2.0 * j / (n - 1);
            positions.insert(positions.end(), {float(x), 0.0f, float(z)});
            normals.insert(normals.end(), {0.0f, 1.0f, 0.0f});
            uvs.insert(uvs.end(), {float(i) / (n - 1), float(j) / (n - 1)});
        }
    std::vector<std::uint16_t> indices;
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const auto at = [&](int ii, int jj) { return std::uint16_t(jj * n + ii); };
            // Counter-clockwise seen from +Y.
            indices.insert(indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j),
                                           at(i + 1, j + 1), at(i + 1, j)});
        }
    json targets = json::array();
    for (int k = 0; k < 8; ++k) {
        const double cx = 0.6 * std::cos(k * kPi / 4), cz = 0.6 * std::sin(k * kPi / 4);
        std::vector<float> dp, dn;
        for (std::size_t v = 0; v < positions.size(); v += 3) {
            const double x = positions[v] - cx, z = positions[v + 2] - cz;
            const double height = bumpHeight * std::exp(-(x * x + z * z) / (bumpRadius * bumpRadius));
            const double hx = height * -2.0 * x / (bumpRadius * bumpRadius);
            const double hz = height * -2.0 * z / (bumpRadius * bumpRadius);
            const glm::dvec3 normal = glm::normalize(glm::dvec3(-hx, 1.0, -hz));
            dp.insert(dp.end(), {0.0f, float(height), 0.0f});
            dn.insert(dn.end(), {float(normal.x), float(normal.y - 1.0), float(normal.z)});
        }
        targets.push_back({{"POSITION", g.floats(dp, "VEC3", 3)}, {"NORMAL", g.floats(dn, "VEC3", 3)}});
    }
    json primitive = {{"attributes",
                       {{"POSITION", g.floats(positions, "VEC3", 3)},
                        {"NORMAL", g.floats(normals, "VEC3", 3)},
                        {"TEXCOORD_0", g.floats(uvs, "VEC2", 2)}}},
                      {"indices", g.indices(indices, kUShort)},
                      {"targets", targets}};
    g.push("meshes", {{"name", "Sheet"},
                      {"primitives", json::array({primitive})},
                      {"weights", {0.5, 0, 0, 0, 0, 0, 0, 0}}});
    g.push("nodes", {{"name", "Plane"}, {"mesh", 0}});
    g.doc["scene"] = 0;
    g.doc["scenes"] = json::array({{{"nodes", {0}}}});
    std::vector<float> weights;
    for (int key = 0; key < 3; ++key)
        for (int k = 0; k < 8; ++k)
            weights.push_back(float((k + key) % 3) / 2.0f);
    const int times = g.floats({0, 1, 2}, "SCALAR", 1);
    const int values = g.floats(weights, "SCALAR", 1);
    g.push("animations", {{"name", "Ripple"},
                          {"samplers", json::array({sampler(times, values, "LINEAR")})},
                          {"channels", json::array({channel(0, 0, "weights")})}});
    return g.write(path);
}

namespace {

// The tall box's primitive (positions, normals, UVs, indices) in `g`.
json tallBoxPrimitive(Gltf& g);

} // namespace

std::string writeTallBox(const std::string& path)
{
    Gltf g;
    g.meshNode(tallBoxPrimitive(g), {{"name", "Tower"}});
    return g.write(path);
}

namespace {

// The tower-on-ground document, materials 0 "Coat" and 1 "Floor".
Gltf towerOnGround();

// `image` as PNG bytes (written beside `path` and read back).
std::vector<unsigned char> pngBytes(const fur::Image& image, const std::string& path)
{
    const std::string file = path + ".texture.png";
    fur::writePng(image, file);
    std::ifstream in(file, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::filesystem::remove(file);
    return bytes;
}

fur::Image checker(int size, const std::array<int, 3>& a, const std::array<int, 3>& b)
{
    fur::Image image(size, size, 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < 3; ++c)
                image.at(x, y, c) = float(((x + y) % 2 == 0 ? a : b)[std::size_t(c)]) / 255.0f;
    return image;
}

} // namespace

fur::Mesh mirroredUvQuads()
{
    fur::Mesh m;
    const auto quad = [&](float x0, float x1, float u0, float u1) {
        const auto base = std::uint32_t(m.positions.size());
        m.positions.insert(m.positions.end(), {{x0, 0, 0}, {x1, 0, 0}, {x1, 1, 0}, {x0, 1, 0}});
        m.uvs.insert(m.uvs.end(), {{u0, 0}, {u1, 0}, {u1, 1}, {u0, 1}});
        m.normals.insert(m.normals.end(), 4, {0, 0, 1});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    };
    quad(-1.0f, 0.0f, 0.0f, 0.5f);
    quad(0.0f, 1.0f, 1.0f, 0.5f);
    return m;
}

fur::Mesh twoDensityIslands(double rightDensity)
{
    fur::Mesh m;
    constexpr int kQuads = 8;
    const auto island = [&](float x0, float x1, double density, glm::dvec2 offset) {
        const auto base = std::uint32_t(m.positions.size());
        for (int j = 0; j <= kQuads; ++j)
            for (int i = 0; i <= kQuads; ++i) {
                const double x = x0 + (x1 - x0) * i / kQuads, y = -25.0 + 50.0 * j / kQuads;
                m.positions.emplace_back(float(x), float(y), 0.0f);
                m.normals.emplace_back(0.0f, 0.0f, 1.0f);
                m.uvs.emplace_back(glm::dvec2(x, y) / 50.0 * density + offset);
            }
        for (int j = 0; j < kQuads; ++j)
            for (int i = 0; i < kQuads; ++i) {
                const std::uint32_t a = base + std::uint32_t(j * (kQuads + 1) + i), b = a + 1,
                                    c = a + kQuads + 2, d = a + kQuads + 1;
                m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
            }
    };
    island(-25.0f, 0.0f, 1.0, {0.0, 0.0});
    island(0.0f, 25.0f, rightDensity, {2.0, 0.0});
    return m;
}

fur::Image coatTexture()
{
    return checker(4, kCoatTexelA, kCoatTexelB);
}

fur::Image floorTexture()
{
    return checker(2, kFloorTexelA, kFloorTexelB);
}

std::string writeTexturedTowerOnGround(const std::string& path, Storage storage, FloorImage floor)
{
    Gltf g = towerOnGround();
    const std::vector<unsigned char> coat = pngBytes(coatTexture(), path);
    g.bin.resize((g.bin.size() + 3) / 4 * 4);
    const int coatView =
        g.push("bufferViews", {{"buffer", 0}, {"byteOffset", g.bin.size()}, {"byteLength", coat.size()}});
    g.bin.insert(g.bin.end(), coat.begin(), coat.end());
    g.push("images", {{"bufferView", coatView}, {"mimeType", "image/png"}, {"name", "coat"}});
    const std::vector<unsigned char> floorPng = pngBytes(floorTexture(), path);
    if (floor == FloorImage::DataUri) {
        g.push("images", {{"uri", "data:image/png;base64," + base64(floorPng)}, {"name", "floor"}});
    } else {
        const std::filesystem::path beside = std::filesystem::path(path).parent_path() / "floor tex.png";
        writeBytes(beside.string(), floorPng.data(), floorPng.size());
        g.push("images", {{"uri", "floor%20tex.png"}, {"name", "floor"}});
    }
    g.push("textures", {{"source", 0}});
    g.push("textures", {{"source", 1}});
    g.doc["materials"][0]["pbrMetallicRoughness"] = {{"baseColorTexture", {{"index", 0}}}};
    g.doc["materials"][1]["pbrMetallicRoughness"] = {
        {"baseColorFactor", {kFloorFactor[0], kFloorFactor[1], kFloorFactor[2], kFloorFactor[3]}},
        {"baseColorTexture", {{"index", 1}, {"texCoord", 0}}}};
    return g.write(path, storage);
}

std::string writeTowerOnGround(const std::string& path)
{
    return towerOnGround().write(path);
}

namespace {

Gltf towerOnGround()
{
    Gltf g;
    json tower = tallBoxPrimitive(g);
    tower["material"] = g.push("materials", {{"name", "Coat"}});
    const int towerMesh = g.push("meshes", {{"name", "TowerMesh"}, {"primitives", json::array({tower})}});
    const std::vector<float> ground = {-2, -1.5f, -2, -2, -1.5f, 2, 2, -1.5f, 2, 2, -1.5f, -2};
    const std::vector<float> up = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
    const std::vector<float> uvs = {0, 0, 0, 1, 1, 1, 1, 0};
    json plane = {
        {"attributes",
         {{"POSITION", g.floats(ground, "VEC3", 3)},
          {"NORMAL", g.floats(up, "VEC3", 3)},
          {"TEXCOORD_0", g.floats(uvs, "VEC2", 2)}}},
        {"indices", g.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort)},
        {"material",
         g.push("materials",
                {{"name", "Floor"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.5, 0.3, 1.0}}}}})}};
    const int planeMesh = g.push("meshes", {{"name", "Disc"}, {"primitives", json::array({plane})}});
    g.push("nodes", {{"name", "Tower"}, {"mesh", towerMesh}});
    g.push("nodes", {{"name", "Ground"}, {"mesh", planeMesh}});
    g.doc["scene"] = 0;
    g.doc["scenes"] = json::array({{{"nodes", {0, 1}}}});
    return g;
}

json tallBoxPrimitive(Gltf& g)
{
    const glm::dvec3 half(0.5, 1.5, 0.5);
    std::vector<float> positions, normals, uvs;
    std::vector<std::uint16_t> indices;
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a)
        for (const double sign : {1.0, -1.0}) {
            const glm::dvec3 normal = axes[a] * sign;
            const glm::dvec3 u = axes[(a + 1) % 3] * sign, v = glm::cross(normal, u); // u x v = normal
            const auto base = std::uint16_t(positions.size() / 3);
            for (const auto& [su, sv] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
                const glm::dvec3 p = (normal + u * su + v * sv) * half;
                positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
                normals.insert(normals.end(), {float(normal.x), float(normal.y), float(normal.z)});
                uvs.insert(uvs.end(), {float(su * 0.5 + 0.5), float(sv * 0.5 + 0.5)});
            }
            indices.insert(indices.end(), {base, std::uint16_t(base + 1), std::uint16_t(base + 2), base,
                                           std::uint16_t(base + 2), std::uint16_t(base + 3)});
        }
    return {{"attributes",
             {{"POSITION", g.floats(positions, "VEC3", 3)},
              {"NORMAL", g.floats(normals, "VEC3", 3)},
              {"TEXCOORD_0", g.floats(uvs, "VEC2", 2)}}},
            {"indices", g.indices(indices, kUShort)}};
}

} // namespace

} // namespace furtest
