// Grooming by hand-worked cases (docs/grooming.md): the reference's strand
// geometry (white box: core/src/reference), tangent frames from UVs and from
// glTF, the direction generators and the preset's groom block.

#include "reference/reference_shells.hpp"

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/render/camera.hpp>
#include <fur/texture/texture_generator.hpp>

#include "furtest/gltf_writer.hpp"
#include "furtest/test_meshes.hpp"
#include "furtest/test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>

using testing::HasSubstr;

namespace {

constexpr double kPi = std::numbers::pi;

// A constant direction map of (red, green).
fur::Image constantMap(double red, double green)
{
    fur::Image map(4, 4, 2);
    for (std::size_t i = 0; i < map.pixels.size(); i += 2) {
        map.pixels[i] = float(red);
        map.pixels[i + 1] = float(green);
    }
    map.highDynamicRange = true; // exactly these values, not rounded to k/255
    return map;
}

fur::reference::StrandShape straightUp(double length)
{
    fur::reference::StrandShape s;
    s.normal = {0, 0, 1};
    s.tangent = {1, 0, 0};
    s.combDirection = {1, 0, 0};
    s.length = length;
    return s;
}

// Simpson's rule with many steps: an independent quadrature for the check.
template <class F> double simpson(F f, double a, double b, int n = 20000)
{
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i)
        sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
    return sum * h / 3.0;
}

} // namespace

TEST(Groom, AFullStrengthCombAlongPlusUMovesTheTipAsWorkedByHand)
{
    // Profile 1: the direction turns linearly to 90 degrees at the tip, a
    // quarter circle of length L: the tip is L (2 / pi) along +T and +N.
    fur::reference::StrandShape s = straightUp(3.0);
    s.tipAngle = kPi / 2.0;
    s.profile = 1.0;
    const glm::dvec3 tip = s.offset(1.0);
    EXPECT_NEAR(tip.x, 3.0 * 2.0 / kPi, 1e-9);
    EXPECT_NEAR(tip.y, 0.0, 1e-12);
    EXPECT_NEAR(tip.z, 3.0 * 2.0 / kPi, 1e-9);
    // Halfway: L / (pi / 2) (1 - cos(pi / 4)) along T, L / (pi / 2) sin(pi / 4) along N.
    const glm::dvec3 half = s.offset(0.5);
    EXPECT_NEAR(half.x, 3.0 / (kPi / 2.0) * (1.0 - std::cos(kPi / 4.0)), 1e-9);
    EXPECT_NEAR(half.z, 3.0 / (kPi / 2.0) * std::sin(kPi / 4.0), 1e-9);
    // Profile 2: the Fresnel-like integrals of sin and cos (pi / 2 s^2).
    s.profile = 2.0;
    const glm::dvec3 curved = s.offset(1.0);
    EXPECT_NEAR(curved.x, 3.0 * simpson([](double x) { return std::sin(kPi / 2.0 * x * x); }, 0.0, 1.0),
                1e-8);
    EXPECT_NEAR(curved.z, 3.0 * simpson([](double x) { return std::cos(kPi / 2.0 * x * x); }, 0.0, 1.0),
                1e-8);
}

TEST(Groom, TheDirectionMapTurnsTheStrandTowardsPlusTOnAPlane)
{
    // The plane's UVs run along +X (u) and +Y (v), normals +Z: a map of +u
    // (red 1, green 0.5) at strength 1 combs every strand towards +X.
    const fur::Mesh plane = fur::makePlane(25.0, 2);
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.groom.strength = 1.0;
    const std::vector<glm::vec4> tangents = fur::tangentFrames(plane);
    std::vector<glm::dvec3> normals;
    for (const glm::vec3& n : plane.normals)
        normals.emplace_back(n);
    const std::vector<double> hair(plane.vertexCount(), 1.0);
    const auto shapes = fur::reference::strandShapes(preset, plane, constantMap(1.0, 0.5), glm::dmat4(1.0),
                                                     normals, tangents, nullptr, hair);
    const double length = preset.shells.layers * preset.shells.thickness;
    for (const auto& s : shapes) {
        EXPECT_NEAR(s.tangent.x, 1.0, 1e-6);
        EXPECT_NEAR(s.tipAngle, kPi / 2.0, 1e-12);
        const glm::dvec3 tip = s.offset(1.0);
        EXPECT_NEAR(tip.x, length * 2.0 / kPi, 1e-6 * length);
        EXPECT_NEAR(tip.z, length * 2.0 / kPi, 1e-6 * length);
    }
    // +v (green 1) along +Y; half a vector (red 0.75) half the turn, less
    // the neutral band of 1.5/255 a component (docs/grooming.md); a texel
    // within the band no turn at all.
    EXPECT_NEAR(fur::reference::strandShapes(preset, plane, constantMap(0.5, 1.0), glm::dmat4(1.0), normals,
                                             tangents, nullptr, hair)[0]
                    .combDirection.y,
                1.0, 1e-6);
    EXPECT_NEAR(fur::reference::strandShapes(preset, plane, constantMap(0.75, 0.5), glm::dmat4(1.0), normals,
                                             tangents, nullptr, hair)[0]
                    .tipAngle,
                kPi / 2.0 * (0.5 - 1.5 / 255.0) / (1.0 - 1.5 / 255.0), 1e-6);
    EXPECT_EQ(fur::reference::strandShapes(preset, plane, constantMap(128.0 / 255.0, 127.0 / 255.0),
                                           glm::dmat4(1.0), normals, tangents, nullptr, hair)[0]
                  .tipAngle,
              0.0);
    // No map, no comb: straight up.
    const auto unmapped = fur::reference::strandShapes(preset, plane, fur::Image{}, glm::dmat4(1.0), normals,
                                                       tangents, nullptr, hair);
    EXPECT_EQ(unmapped[0].tipAngle, 0.0);
}

TEST(Groom, GravityHangsTheEquatorsStrandsDownAsTheModelTurns)
{
    const fur::Mesh sphere = fur::makeUvSphere(25.0, 24, 12);
    fur::Preset preset = *fur::findBuiltinPreset("timber-wolf");
    preset.groom.gravity = 0.8;
    std::vector<glm::dvec3> normals;
    for (const glm::vec3& n : sphere.normals)
        normals.emplace_back(n);
    const std::vector<double> hair(sphere.vertexCount(), 1.0);
    const std::vector<glm::vec4> tangents = fur::tangentFrames(sphere);
    // Upright, turned on the turntable, and tipped over onto its side: the
    // world's down is -Z (the shapes' up reversed) in every case.
    const glm::dmat4 models[] = {glm::dmat4(1.0), fur::turntable(1.1),
                                 glm::rotate(glm::dmat4(1.0), kPi / 2.0, glm::dvec3(1.0, 0.0, 0.0))};
    for (const glm::dmat4& model : models) {
        const auto shapes = fur::reference::strandShapes(preset, sphere, fur::Image{}, model, normals,
                                                         tangents, nullptr, hair);
        const glm::dmat3 linear(model);
        // A strand that starts level turns down by phi(s) = g (pi / 2) s^k
        // (k the wind's stiffness): its tip is L (int cos phi) out and
        // L (int sin phi) down.
        const double g = preset.groom.gravity, k = preset.wind.stiffness;
        const double out =
            simpson([&](double s) { return std::cos(g * kPi / 2.0 * std::pow(s, k)); }, 0.0, 1.0);
        const double down =
            simpson([&](double s) { return std::sin(g * kPi / 2.0 * std::pow(s, k)); }, 0.0, 1.0);
        int equator = 0;
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            const glm::dvec3 worldNormal = glm::normalize(linear * normals[i]);
            if (std::abs(worldNormal.z) > 1e-6)
                continue; // only where the strand starts out level
            ++equator;
            const glm::dvec3 worldTip = linear * shapes[i].offset(1.0);
            const double length = shapes[i].length;
            EXPECT_NEAR(worldTip.z, -down * length, 1e-6 * length) << i;
            EXPECT_NEAR(glm::dot(worldTip, worldNormal), out * length, 1e-6 * length) << i;
            EXPECT_LT(worldTip.z, -0.2 * length); // well below the root
        }
        EXPECT_GE(equator, 12);
    }
}

TEST(Groom, BentStrandsKeepTheirLength)
{
    // The strongest comb and gravity there are, every profile and stiffness:
    // the tip never gets further from the root than the strand is long (a
    // shear would take it to sqrt(2) L), and the curve's length is L.
    for (const double profile : {0.25, 1.0, 4.0})
        for (const double stiffness : {0.0, 1.0, 2.75})
            for (const glm::dvec3 gravity :
                 {glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)}) {
                fur::reference::StrandShape s = straightUp(2.0);
                s.tipAngle = kPi / 2.0;
                s.profile = profile;
                s.gravity = gravity;
                s.gravityStrength = 1.0;
                s.stiffness = stiffness;
                EXPECT_LE(glm::length(s.offset(1.0)), 2.0 * 1.0000001);
                // The arc length from many small chords is the full length.
                double arc = 0.0;
                glm::dvec3 previous(0.0);
                for (int k = 1; k <= 200; ++k) {
                    const glm::dvec3 next = s.offset(k / 200.0);
                    arc += glm::length(next - previous);
                    previous = next;
                }
                EXPECT_NEAR(arc, 2.0, 2.0 * 0.01) << profile << " " << stiffness;
                EXPECT_NEAR(glm::length(s.direction(0.7)), 1.0, 1e-12);
            }
}

TEST(Groom, GeneratedTangentsFollowUAndKeepAMirroredIslandsHandedness)
{
    // The left quad's u runs with +X, the right one's is mirrored (u runs
    // -X); v runs +Y on both.
    fur::Mesh m = furtest::mirroredUvQuads();
    fur::generateTangents(m);
    fur::validateMesh(m, "test");
    for (int v = 0; v < 4; ++v) {
        EXPECT_NEAR(m.tangents[std::size_t(v)].x, 1.0f, 1e-6f);
        EXPECT_EQ(m.tangents[std::size_t(v)].w, 1.0f);
        EXPECT_NEAR(m.tangents[std::size_t(v + 4)].x, -1.0f, 1e-6f);
        EXPECT_EQ(m.tangents[std::size_t(v + 4)].w, -1.0f);
        // On both, w cross(N, T) is +v's direction, +Y.
        const glm::vec3 n = m.normals[std::size_t(v + 4)];
        const glm::vec4 t = m.tangents[std::size_t(v + 4)];
        EXPECT_NEAR((glm::cross(n, glm::vec3(t)) * t.w).y, 1.0f, 1e-6f);
    }
    // A triangle without UV area still gets a unit tangent in the tangent plane.
    fur::Mesh flat = m;
    for (glm::vec2& uv : flat.uvs)
        uv = {0.5f, 0.5f};
    fur::generateTangents(flat);
    for (std::size_t i = 0; i < flat.tangents.size(); ++i) {
        EXPECT_NEAR(glm::length(glm::vec3(flat.tangents[i])), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::vec3(flat.tangents[i]), flat.normals[i]), 0.0f, 1e-6f);
    }
}

TEST(Groom, TheImporterReadsTangentsAndFlipsTheirHandednessWithAMirror)
{
    furtest::TempDir dir;
    furtest::Gltf g;
    const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::vector<float> uvs = {0, 0, 1, 0, 1, 1, 0, 1};
    // A file's tangents say -X with handedness -1 (its own convention).
    const std::vector<float> tangents = {-1, 0, 0, -1, -1, 0, 0, -1, -1, 0, 0, -1, -1, 0, 0, -1};
    furtest::json p = {
        {"attributes",
         {{"POSITION", g.floats(quad, "VEC3", 3)},
          {"NORMAL", g.floats(normals, "VEC3", 3)},
          {"TEXCOORD_0", g.floats(uvs, "VEC2", 2)},
          {"TANGENT", g.floats(tangents, "VEC4", 4)}}},
        {"indices", g.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, furtest::kUShort)}};
    g.meshNode(p);
    fur::ImportedMesh im = fur::importGltf(g.write(dir.file("t.gltf")));
    EXPECT_THAT(im.attributes, testing::Contains("TANGENT"));
    ASSERT_EQ(im.mesh.tangents.size(), 4u);
    EXPECT_EQ(im.mesh.tangents[0], glm::vec4(-1, 0, 0, -1));
    // Mirrored in X by its node: the tangent mirrors, the handedness flips.
    g.doc["nodes"][0]["scale"] = {-1, 1, 1};
    im = fur::importGltf(g.write(dir.file("mirrored.gltf")));
    EXPECT_NEAR(im.mesh.tangents[0].x, 1.0f, 1e-6f);
    EXPECT_EQ(im.mesh.tangents[0].w, 1.0f);
    // Without TANGENT: generated from the UVs (+u is +X here).
    p["attributes"].erase("TANGENT");
    furtest::Gltf plain;
    plain.doc = g.doc;
    plain.bin = g.bin;
    plain.doc["meshes"][0]["primitives"][0] = p;
    plain.doc["nodes"][0].erase("scale");
    im = fur::importGltf(plain.write(dir.file("plain.gltf")));
    EXPECT_THAT(im.attributes, testing::Contains("TANGENT (generated)"));
    EXPECT_NEAR(im.mesh.tangents[0].x, 1.0f, 1e-6f);
    EXPECT_EQ(im.mesh.tangents[0].w, 1.0f);
}

TEST(Groom, DirectionGeneratorsPointWhereTheirParametersSay)
{
    const auto vectorAt = [](const fur::Image& map, int x, int y) {
        return glm::dvec2(map.at(x, y, 0) * 2.0 - 1.0, map.at(x, y, 1) * 2.0 - 1.0);
    };
    fur::GeneratorSpec combed{"combed", 1, 64, {{"angle", 90.0}, {"jitter", 0.0}}, {}};
    const fur::Image up = fur::generateTexture(combed);
    ASSERT_EQ(up.channels, 2);
    EXPECT_NEAR(vectorAt(up, 10, 20).x, 0.0, 1.0 / 255.0 + 1e-6);
    EXPECT_NEAR(vectorAt(up, 10, 20).y, 1.0, 1.0 / 255.0 + 1e-6);
    // A parting along u at v = 0.25 (row 16 of 64), full magnitude from
    // width 0.1 on: +v above it (row 24, v = 0.38), -v below (row 7, v = 0.12).
    fur::GeneratorSpec parting{"parting", 1, 64, {{"jitter", 0.0}}, {}};
    const fur::Image part = fur::generateTexture(parting);
    EXPECT_GT(vectorAt(part, 5, 24).y, 0.99);
    EXPECT_LT(vectorAt(part, 5, 7).y, -0.99);
    EXPECT_NEAR(vectorAt(part, 5, 24).x, 0.0, 0.01);
    // Summed |divergence| and |curl| of a map's field, by central differences (wrapping).
    const auto divergenceAndCurl = [&](const fur::Image& map) {
        double divergence = 0.0, curl = 0.0;
        const int n = map.width;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const glm::dvec2 r = vectorAt(map, (x + 1) % n, y), l = vectorAt(map, (x + n - 1) % n, y);
                const glm::dvec2 u = vectorAt(map, x, (y + 1) % n), d = vectorAt(map, x, (y + n - 1) % n);
                divergence += std::abs((r.x - l.x) + (u.y - d.y));
                curl += std::abs((r.y - l.y) - (u.x - d.x));
            }
        return std::pair{divergence, curl};
    };
    // A swirl has no sinks: its divergence is small against its curl.
    const auto [swirlDivergence, swirlCurl] =
        divergenceAndCurl(fur::generateTexture({"swirl", 3, 128, {}, {}}));
    EXPECT_LT(swirlDivergence, 0.5 * swirlCurl) << swirlDivergence << " " << swirlCurl;
    // The parting's combing is all divergence (away from the line), for contrast.
    const auto [partingDivergence, partingCurl] = divergenceAndCurl(part);
    EXPECT_GT(partingDivergence, 2.0 * partingCurl);
}

TEST(Groom, ADirectionFileNeedsTwoChannelsAndKeepsRedAndGreen)
{
    furtest::TempDir dir;
    fur::Image grey(4, 4, 1);
    fur::writePng(grey, dir.file("grey.png"));
    try {
        fur::loadSlot(fur::TextureSlot::fromFile(dir.file("grey.png")), fur::TextureUse::Direction, "",
                      "/textures/direction");
        ADD_FAILURE() << "a one-channel direction map must be refused";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("/textures/direction"));
        EXPECT_THAT(e.what(), HasSubstr("two channels"));
    }
    fur::Image rgb(4, 4, 3);
    for (std::size_t i = 0; i < rgb.pixels.size(); i += 3)
        rgb.pixels[i] = 1.0f, rgb.pixels[i + 1] = 0.0f, rgb.pixels[i + 2] = 1.0f;
    fur::writePng(rgb, dir.file("rgb.png"));
    const fur::Image map = fur::loadSlot(fur::TextureSlot::fromFile(dir.file("rgb.png")),
                                         fur::TextureUse::Direction, "", "/textures/direction");
    ASSERT_EQ(map.channels, 2);
    EXPECT_EQ(map.at(1, 1, 0), 1.0f);
    EXPECT_EQ(map.at(1, 1, 1), 0.0f);
}

TEST(Groom, ThePresetsGroomBlockIsOptionalRoundTripsAndChecksItsRanges)
{
    const std::string leopard = furtest::readFile(std::string(FUR_SOURCE_DIR) + "/presets/leopard.json");
    fur::Preset p = fur::parsePreset(leopard, "leopard.json");
    EXPECT_FALSE(p.groom.on());
    EXPECT_EQ(fur::presetToJson(p), leopard); // the demo's file: no groom block, no direction slot
    p.groom = {0.7, 2.0, 0.4, {0.0, -1.0, 0.0}};
    p.textures.direction = fur::TextureSlot::fromGenerator({"swirl", 4, 128, {{"scale", 5.0}}, {}});
    const std::string text = fur::presetToJson(p);
    EXPECT_EQ(fur::parsePreset(text, "groomed.json"), p);
    fur::Preset meshDown = p;
    meshDown.groom.gravityDirection = glm::dvec3(0.0);
    EXPECT_THAT(fur::presetToJson(meshDown), HasSubstr("\"gravityDirection\": null"));
    EXPECT_EQ(fur::parsePreset(fur::presetToJson(meshDown), "down.json"), meshDown);
    const auto errorOf = [&](const std::string& from, const std::string& to) {
        std::string changed = text;
        const std::size_t at = changed.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        changed.replace(at, from.size(), to);
        try {
            fur::parsePreset(changed, "bad.json");
        } catch (const fur::Error& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_THAT(errorOf("\"strength\": 0.7", "\"strength\": 1.5"), HasSubstr("/groom/strength"));
    EXPECT_THAT(errorOf("\"profile\": 2.0", "\"profile\": 0.1"), HasSubstr("/groom/profile"));
    EXPECT_THAT(errorOf("\"gravity\": 0.4", "\"gravity\": -0.1"), HasSubstr("/groom/gravity"));
    // A mask is no direction: refused when loaded (the strands generator's
    // random channels are the strand shape's, not a vector).
    fur::Preset masked = p;
    masked.textures.direction = fur::TextureSlot::fromGenerator({"strands", 1, 64, {}, {}});
    EXPECT_THROW(fur::loadMaterialTextures(masked.textures, ""), fur::Error);
}
