// fur export --web: the preview page in a real browser (Debian's chromium,
// headless, driven by playwright-core: tests/gltf/web_frames.mjs) against
// fur render with the same flags (docs/web-runtime.md). The browser cases
// run where $FUR_WEB_TESTS is 1: scripts/web-check, which scripts/test
// --full runs, sets it; elsewhere they say they skipped.

#include "cli_run.hpp"

#include <furtest/gltf_writer.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_io.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

using furtest::CliRun;
using furtest::runFur;
using testing::HasSubstr;

namespace {

constexpr double kUnlitFloorDb = 40.0; // two rasterisers running the original demo differ by 44-48 dB
constexpr double kLitFloorDb = 38.0;   // issue 34's figure for lit fur

bool browserTests()
{
    const char* on = std::getenv("FUR_WEB_TESTS");
    return on && std::string(on) == "1";
}

// The pages NAME=PATH under `root` in one browser: their canvases into
// root/frames/NAME.png (or NAME.error), the script's output returned.
CliRun framesOf(const std::filesystem::path& root, const std::vector<std::string>& pages,
                const std::vector<std::string>& refused = {})
{
    std::string command =
        "FUR_GLTF_NPM='" FUR_SOURCE_DIR "/build/npm/gltf-tests' node '" FUR_SOURCE_DIR
        "/tests/gltf/web_frames.mjs' --gl \"${FUR_WEB_GL:-lavapipe}\" --root . --out frames";
    for (const std::string& r : refused)
        command += " --expect-error " + r;
    for (const std::string& p : pages)
        command += " '" + p + "'";
    return furtest::runCommand(command, root);
}

// $FUR_WEB_KEEP names a folder that keeps a browser case's pages and
// frames (its temporary folder copied there as it ends), to look at.
class KeptOnRequest {
public:
    explicit KeptOnRequest(const furtest::TempDir& dir) : m_dir(dir) {}
    KeptOnRequest(const KeptOnRequest&) = delete;
    KeptOnRequest& operator=(const KeptOnRequest&) = delete;
    ~KeptOnRequest()
    {
        const char* keep = std::getenv("FUR_WEB_KEEP");
        if (!keep || !*keep)
            return;
        std::error_code ec;
        std::filesystem::copy(
            m_dir.path(), keep,
            std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing, ec);
    }

private:
    const furtest::TempDir& m_dir;
};

struct Measured {
    double psnr = 0.0;
    double p999 = 0.0;
    std::size_t pixels = 0;
};

Measured furPixels(const std::string& a, const std::string& b)
{
    const float grey[3] = {0.3f, 0.3f, 0.3f};
    const fur::FurPixelDifference d =
        fur::compareFurPixels(fur::loadImage(a).image, fur::loadImage(b).image, grey);
    return {d.within.psnr, d.p999 * 255.0, d.pixels};
}

// A built-in preset's shading (a preset file's name: unlit, the case says otherwise).
bool unlit(const std::string& id)
{
    const auto preset = fur::findBuiltinPreset(id);
    return !preset || preset->shading.model == fur::ShadingModel::Unlit;
}

// One page against fur render: `fur export EXPORT --web NAME --shadows off`
// (the page draws no body shadow), the page at NAME/index.html?QUERY, and
// `fur render RENDER --shadows off --stats`, whose --stats must say `stats`
// where given (the variant the case is for); lit: the lit threshold.
struct PageCase {
    std::string name, exportArgs, query, renderArgs;
    bool lit = false;
    std::string stats;
};

// Every case's page in one browser against fur render, on fur pixels: at
// least `minPixels` of them and the case's threshold; each case's figures
// printed.
void expectPagesDrawAsFurRender(const furtest::TempDir& dir, const std::vector<PageCase>& cases,
                                std::size_t minPixels)
{
    std::vector<std::string> pages;
    for (const PageCase& c : cases) {
        const CliRun e = runFur("export " + c.exportArgs + " --web " + c.name + " --shadows off", dir.path());
        ASSERT_EQ(e.exitCode, 0) << c.name << ": " << e.output;
        pages.push_back(c.name + "=" + c.name + "/index.html?" + c.query);
    }
    const CliRun browser = framesOf(dir.path(), pages);
    std::cout << browser.output;
    ASSERT_EQ(browser.exitCode, 0) << browser.output;
    for (const PageCase& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string reference = "frames/" + c.name + "-fur.png";
        const CliRun ref =
            runFur("render " + c.renderArgs + " --shadows off --stats --out " + reference, dir.path());
        ASSERT_EQ(ref.exitCode, 0) << ref.output;
        if (!c.stats.empty()) {
            EXPECT_THAT(ref.output, HasSubstr(c.stats));
        }
        const Measured m = furPixels(dir.file(reference), dir.file("frames/" + c.name + ".png"));
        std::cout << c.name << (c.lit ? " (lit)" : "") << ": fur pixels " << m.pixels << ", " << m.psnr
                  << " dB, p99.9 " << m.p999 << "/255\n";
        EXPECT_GT(m.pixels, minPixels);
        EXPECT_GE(m.psnr, c.lit ? kLitFloorDb : kUnlitFloorDb);
    }
}

// A preset file in `dir`: built-in `id` changed by `change`, as NAME.json.
template <class Change>
std::string presetFile(const furtest::TempDir& dir, const std::string& id, const std::string& name,
                       Change change)
{
    fur::Preset p = *fur::findBuiltinPreset(id);
    change(p);
    fur::savePresetFile(p, dir.file(name + ".json"));
    return name + ".json";
}

} // namespace

// Each case's temporary folder, kept where $FUR_WEB_KEEP says.
class WebPreview : public testing::Test {
protected:
    static constexpr const char* kBrowserCasesOnly =
        "the browser cases run under scripts/web-check (FUR_WEB_TESTS=1)";
    furtest::TempDir dir;
    const KeptOnRequest kept{dir};
};

TEST_F(WebPreview, TheExportIsOneFolderWithThePageTheRuntimeAndThreeJs)
{
    const CliRun r = runFur("export leopard --web site", dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* file :
         {"index.html", "preview.js", "fur.glb", "fur/index.js", "fur/shaders.js", "fur/fur_mesh.js",
          "three/three.module.js", "three/three.core.js", "three/addons/loaders/GLTFLoader.js",
          "three/addons/controls/OrbitControls.js", "three/LICENSE"})
        EXPECT_TRUE(std::filesystem::exists(dir.path() / "site" / file)) << file;
    // The shaders are the core's own: the sway's constants as wind.glsl has them.
    EXPECT_THAT(furtest::readFile(dir.file("site/fur/shaders.js")), HasSubstr("0.1376"));
    // No address outside the folder: the import map points into it.
    const std::string page = furtest::readFile(dir.file("site/index.html"));
    EXPECT_THAT(page, HasSubstr("\"three\": \"./three/three.module.js\""));
    EXPECT_THAT(page, testing::Not(HasSubstr("http")));
    furtest::expectFailure("export leopard --web a --gltf b.glb", dir.path(), 2, "one of them");
}

TEST_F(WebPreview, EveryBuiltinPresetDrawsInChromiumAsFurRenderDoes)
{
    if (!browserTests())
        GTEST_SKIP() << kBrowserCasesOnly;
    // Every built-in on the box at the demo's camera and on the sphere; the
    // lit ones under the default stage without its shadow: its three lights
    // fixed to the camera, its hemisphere.
    std::vector<PageCase> cases;
    for (const fur::BuiltinPreset& p : fur::builtinPresets())
        for (const std::string mesh : {"box", "sphere"})
            cases.push_back(
                {p.id + "-" + mesh, p.id + " --mesh " + mesh, "camera=demo&time=1.3&size=320x240&paused=1",
                 "--preset " + p.id + " --mesh " + mesh + " --camera demo --time 1.3 --size 320x240",
                 !unlit(p.id), ""});
    expectPagesDrawAsFurRender(dir, cases, 320u * 240u / 10u);
}

TEST_F(WebPreview, TheStageGoesBesideThePageAndWhatItCannotDrawIsSaid)
{
    // The default stage: its key light casts the body's shadow, which the
    // page does not draw: said on export for a lit preset.
    const CliRun lit = runFur("export silky-fur --web lit", dir.path());
    ASSERT_EQ(lit.exitCode, 0) << lit.output;
    EXPECT_THAT(lit.output,
                HasSubstr("light 0 casts the body's shadow in fur render; the web preview draws none"));
    const nlohmann::json stage = nlohmann::json::parse(furtest::readFile(dir.file("lit/stage.json")));
    EXPECT_EQ(stage["format"], "fur-studio-web-stage");
    ASSERT_EQ(stage["lights"].size(), 3u);
    // The key light, azimuth -40 and elevation 35 fixed to the camera: in
    // the camera's axes (x right, y up, z back to the eye)
    // (cos 35 sin -40, sin 35, cos 35 cos -40) = (-0.52654, 0.57358, 0.62751).
    const nlohmann::json& key = stage["lights"][0];
    EXPECT_EQ(key["space"], "camera");
    EXPECT_TRUE(key["shadows"].get<bool>());
    EXPECT_NEAR(key["direction"][0].get<double>(), -0.52654, 1e-5);
    EXPECT_NEAR(key["direction"][1].get<double>(), 0.57358, 1e-5);
    EXPECT_NEAR(key["direction"][2].get<double>(), 0.62751, 1e-5);
    // The hemisphere, sky (0.36, 0.4, 0.46) over ground (0.2, 0.18, 0.16)
    // along the box's +Z, decoded: band 0 holds their mean over Y0, the
    // z term (index 2) half their difference over Y1 (docs/shading.md).
    const double sky = std::pow((0.36 + 0.055) / 1.055, 2.4), ground = std::pow((0.2 + 0.055) / 1.055, 2.4);
    EXPECT_NEAR(stage["ambient"][0][0].get<double>(), (sky + ground) / 2.0 / 0.282094791773878, 1e-12);
    EXPECT_NEAR(stage["ambient"][2][0].get<double>(), (sky - ground) / 2.0 / 0.48860251190292, 1e-12);
    EXPECT_EQ(stage["ambient"][1][0].get<double>(), 0.0);
    // An unlit preset: the stage written, nothing said about it.
    const CliRun unlitExport = runFur("export leopard --web unlit", dir.path());
    ASSERT_EQ(unlitExport.exitCode, 0);
    EXPECT_THAT(unlitExport.output, testing::Not(HasSubstr("shadow")));
    // A world light at azimuth 90, elevation 0: the stage's Y, for the
    // box (+Z up) the world's +Y.
    const CliRun world = runFur("export silky-fur --web world --light 90,0,2", dir.path());
    ASSERT_EQ(world.exitCode, 0) << world.output;
    const nlohmann::json w =
        nlohmann::json::parse(furtest::readFile(dir.file("world/stage.json")))["lights"][0];
    EXPECT_EQ(w["space"], "world");
    EXPECT_EQ(w["intensity"].get<double>(), 2.0);
    EXPECT_NEAR(w["direction"][0].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(w["direction"][1].get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(w["direction"][2].get<double>(), 0.0, 1e-12);
    furtest::expectFailure("export silky-fur --gltf a.glb --shadows off", dir.path(), 2, "go with --web");
    furtest::expectFailure("export silky-fur --out bundle --light 0,30,1", dir.path(), 2, "go with --web");
}

namespace {

// The demo camera on the box and the sphere, 200 x 150, t = 1.3 s, for the
// preset file NAME.json (presetFile).
PageCase demoView(const std::string& name, const std::string& mesh, bool lit, const std::string& stats = "")
{
    return {name + "-" + mesh,
            name + ".json --mesh " + mesh,
            "camera=demo&time=1.3&size=200x150&paused=1",
            "--preset " + name + ".json --mesh " + mesh + " --camera demo --time 1.3 --size 200x150",
            lit,
            stats};
}

} // namespace

TEST_F(WebPreview, GroomedFurHangsAndCombsAsFurRenderDrawsIt)
{
    if (!browserTests())
        GTEST_SKIP() << kBrowserCasesOnly;
    // A swirl to comb by: the direction turns once across u, 8-bit exact.
    fur::Image swirl(64, 64, 4);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const double a = 2.0 * 3.14159265358979 * (x + 0.5) / 64.0;
            float* p = &swirl.pixels[std::size_t(y * 64 + x) * 4];
            p[0] = float(std::round((0.5 + 0.4 * std::cos(a)) * 255.0) / 255.0);
            p[1] = float(std::round((0.5 + 0.4 * std::sin(a)) * 255.0) / 255.0);
            p[3] = 1.0f;
        }
    fur::writePng(swirl, dir.file("swirl.png"));
    std::vector<PageCase> cases;
    for (const std::string id : {"leopard", "silky-fur"}) {
        presetFile(dir, id, id + "-groomed", [](fur::Preset& p) {
            p.groom.strength = 0.8;
            p.groom.gravity = 0.5;
            p.textures.direction = fur::TextureSlot::fromFile("swirl.png");
        });
        for (const char* mesh : {"box", "sphere"})
            cases.push_back(demoView(id + "-groomed", mesh, !unlit(id), "+groom"));
    }
    expectPagesDrawAsFurRender(dir, cases, 200u * 150u / 10u);
}

TEST_F(WebPreview, FewerShellsThanAuthoredDrawAsTheCoreGroupsThem)
{
    if (!browserTests())
        GTEST_SKIP() << kBrowserCasesOnly;
    // shells.count below the layers, opacity corrected: each drawn shell
    // its group of authored shells composited (FUR_SHELL_GROUPS).
    std::vector<PageCase> cases;
    for (const auto& [id, count] :
         std::vector<std::pair<std::string, int>>{{"leopard", 7}, {"silky-fur", 12}}) {
        presetFile(dir, id, id + "-fewer", [count = count](fur::Preset& p) { p.shells.count = count; });
        cases.push_back(demoView(id + "-fewer", "box", !unlit(id), "+groups"));
    }
    expectPagesDrawAsFurRender(dir, cases, 200u * 150u / 10u);
}

namespace {

// A 2 x 2 plane in y = 0, 17 x 17 vertices, normal +Y, UVs across it,
// _FURLENGTH 0.25 + 1.5 u: short fur at one side, long at the other; its
// node's transform `node` (glTF's keys).
std::string writeLengthPlane(const std::string& path, const nlohmann::json& node = nlohmann::json::object())
{
    furtest::Gltf g;
    std::vector<float> positions, normals, uvs, lengths;
    std::vector<std::uint16_t> indices;
    const int n = 17;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float u = float(i) / float(n - 1), v = float(j) / float(n - 1);
            positions.insert(positions.end(), {2.0f * u - 1.0f, 0.0f, 2.0f * v - 1.0f});
            normals.insert(normals.end(), {0.0f, 1.0f, 0.0f});
            uvs.insert(uvs.end(), {u, v});
            lengths.push_back(0.25f + 1.5f * u);
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const auto a = std::uint16_t(j * n + i), b = std::uint16_t(a + 1), c = std::uint16_t(a + n),
                       d = std::uint16_t(a + n + 1);
            indices.insert(indices.end(), {a, c, b, b, c, d}); // counter-clockwise seen from +Y
        }
    nlohmann::json p = {{"attributes",
                         {{"POSITION", g.floats(positions, "VEC3", 3)},
                          {"NORMAL", g.floats(normals, "VEC3", 3)},
                          {"TEXCOORD_0", g.floats(uvs, "VEC2", 2)},
                          {"_FURLENGTH", g.floats(lengths, "SCALAR", 1)}}},
                        {"indices", g.indices(indices, furtest::kUShort)}};
    g.meshNode(p, node);
    return g.write(path, furtest::Storage::Glb);
}

} // namespace

TEST_F(WebPreview, PerPlaceLengthDrawsAsFurRenderDrawsIt)
{
    if (!browserTests())
        GTEST_SKIP() << kBrowserCasesOnly;
    writeLengthPlane(dir.file("plane.glb"));
    // A length map: a ramp across u in its alpha (read by the channel the
    // slot names), 8-bit exact.
    fur::Image ramp(64, 64, 4);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            float* p = &ramp.pixels[std::size_t(y * 64 + x) * 4];
            p[0] = p[1] = p[2] = 1.0f;
            p[3] = float(std::round((0.2 + 0.8 * (x + 0.5) / 64.0) * 255.0) / 255.0);
        }
    fur::writePng(ramp, dir.file("ramp.png"));
    const std::string view = "--eye 2.2,2.6,2.2 --target 0,0,0 --time 1.3 --size 200x150";
    std::vector<PageCase> cases;
    for (const std::string id : {"leopard", "silky-fur"}) {
        const bool lit = !unlit(id);
        const std::string vertex = presetFile(
            dir, id, id + "-vertex", [](fur::Preset& p) { p.length.source = fur::LengthSource::Vertex; });
        cases.push_back({id + "-vertex", vertex + " --mesh plane.glb",
                         "eye=2.2,2.6,2.2&target=0,0,0&size=200x150&paused=1&time=1.3",
                         "--preset " + vertex + " --mesh plane.glb " + view, lit, "+vertex-length"});
        const auto map = [](fur::Preset& p) {
            p.length.source = fur::LengthSource::Texture;
            p.textures.length = fur::TextureSlot::fromFile("ramp.png");
            p.textures.length.channel = fur::MaskChannel::Alpha;
        };
        presetFile(dir, id, id + "-map", map);
        cases.push_back(demoView(id + "-map", "box", lit, "+length-map"));
        // Once over the mesh's UVs while the rest tiles three times.
        presetFile(dir, id, id + "-mesh-map", [&map](fur::Preset& p) {
            map(p);
            p.length.mapSpace = fur::LengthMapSpace::Mesh;
            p.textures.uvScale = {3.0, 3.0};
        });
        cases.push_back(demoView(id + "-mesh-map", "box", lit, "+length-map(mesh-uv)"));
    }
    expectPagesDrawAsFurRender(dir, cases, 200u * 150u / 10u);
}

TEST_F(WebPreview, ANodeThatTurnsScalesOrMirrorsItsMeshSwaysAsFurRenderSwaysIt)
{
    if (!browserTests())
        GTEST_SKIP() << kBrowserCasesOnly;
    // The core bakes a static node's transform into its vertices and sways
    // the fur there; the runtime does the same (placement.js).
    const double s = std::sin(0.35), c = std::cos(0.35); // 40 degrees about +X, as a quaternion
    writeLengthPlane(
        dir.file("turned.glb"),
        {{"rotation", {s, 0.0, 0.0, c}}, {"scale", {1.5, 0.8, 1.2}}, {"translation", {0.3, -0.2, 0.1}}});
    writeLengthPlane(dir.file("mirrored.glb"), {{"scale", {-1.0, 1.0, 1.0}}});
    std::vector<PageCase> cases;
    cases.push_back(
        {"turned-yaw", "leopard --mesh turned.glb",
         "eye=2.2,2.6,2.2&target=0,0,0&size=200x150&paused=1&time=1.3&yaw=-0.8",
         "--preset leopard --mesh turned.glb --eye 2.2,2.6,2.2 --target 0,0,0 --time 1.3 --size 200x150 "
         "--yaw -0.8",
         false, ""});
    for (const std::string mesh : {"turned", "mirrored"})
        cases.push_back({mesh, "leopard --mesh " + mesh + ".glb",
                         "eye=2.2,2.6,2.2&target=0,0,0&size=200x150&paused=1&time=1.3",
                         "--preset leopard --mesh " + mesh +
                             ".glb --eye 2.2,2.6,2.2 --target 0,0,0 --time 1.3 "
                             "--size 200x150",
                         false, ""});
    expectPagesDrawAsFurRender(dir, cases, 200u * 150u / 10u);
}

TEST_F(WebPreview, TheMeshsColourTriplanarAndTexturedBarePartsDrawAsFurRenderDrawsThem)
{
    if (!browserTests())
        GTEST_SKIP() << kBrowserCasesOnly;
    // The textured tower (its Coat a checker texture) on a textured floor
    // (its Floor texture times a factor of (0.5, 1, 1, 1)).
    furtest::writeTexturedTowerOnGround(dir.file("tower.glb"));
    const std::string view = "eye=5,3,5&target=0,0,0&size=200x150&paused=1&time=1.3";
    const std::string render = " --eye 5,3,5 --target 0,0,0 --time 1.3 --size 200x150";
    std::vector<PageCase> cases;
    // Fur on the tower, the floor bare (drawn as fur render draws it).
    for (const std::string id : {"leopard", "silky-fur"})
        cases.push_back({id + "-tower", id + " --mesh tower.glb --fur-on Tower", view,
                         "--preset " + id + " --mesh tower.glb --fur-on Tower" + render, !unlit(id), ""});
    // The mesh's own colour under the fur, everywhere.
    for (const std::string id : {"leopard", "silky-fur"}) {
        const std::string file = presetFile(dir, id, id + "-mesh-colour", [](fur::Preset& p) {
            p.textures.diffuse = fur::TextureSlot::fromMesh();
        });
        cases.push_back({id + "-mesh-colour", file + " --mesh tower.glb", view,
                         "--preset " + file + " --mesh tower.glb" + render, !unlit(id), "+mesh-colour"});
    }
    // By real size, 30 cm a repeat: each UV island by its own size; and
    // triplanar: the tiled slots on the rest pose's axis planes. Mipmapped:
    // at this size unfiltered strands alias, a pixel's texel left to where
    // each rasteriser samples it.
    for (const std::string id : {"leopard", "silky-fur"}) {
        const std::string bySize = presetFile(dir, id, id + "-by-size", [](fur::Preset& p) {
            p.textures.tileSize = 30.0;
            p.textures.mipmaps = true;
        });
        // (Fur on the tower alone: where two parts' fur overlaps, the core
        // blends their shells interleaved, one instanced draw for both,
        // and the page part by part; docs/web-runtime.md.)
        cases.push_back({id + "-by-size", bySize + " --mesh tower.glb --fur-on Tower", view,
                         "--preset " + bySize + " --mesh tower.glb --fur-on Tower" + render, !unlit(id),
                         "+tile-by-size"});
        const std::string file = presetFile(dir, id, id + "-triplanar", [](fur::Preset& p) {
            p.textures.tileSize = 30.0;
            p.textures.mipmaps = true;
            p.textures.projection = fur::TextureProjection::Triplanar;
        });
        cases.push_back({id + "-triplanar", file + " --mesh tower.glb --fur-on Tower", view,
                         "--preset " + file + " --mesh tower.glb --fur-on Tower" + render, !unlit(id),
                         "+triplanar"});
    }
    expectPagesDrawAsFurRender(dir, cases, 200u * 150u / 10u);
}

TEST_F(WebPreview, ASkinnedCharacterAMorphedPlaneAndACloseUpDrawAsFurRenderDrawsThem)
{
    if (!browserTests())
        GTEST_SKIP() << kBrowserCasesOnly;
    furtest::CylinderOptions strict;
    strict.strict = true;
    furtest::writeBendingCylinder(dir.file("tube.gltf"), strict);
    furtest::CylinderOptions stand = strict;
    stand.platform = true; // a bare prop: drawn as fur render draws it, lit by the stage
    furtest::writeBendingCylinder(dir.file("stand.gltf"), stand);
    furtest::writeMorphingPlane(dir.file("plane.gltf"));
    // Posed by three.js (its mixer, its skeleton, its morph weights) at the
    // clip's time, unlit and lit.
    const auto posed = [](const std::string& name, const std::string& preset, const std::string& mesh,
                          const std::string& clip, const std::string& time, const std::string& eye,
                          const std::string& target, const std::string& fov = "30") {
        const std::string view =
            "eye=" + eye + "&target=" + target + "&fov=" + fov + "&size=160x160&paused=1";
        return PageCase{name,
                        preset + " --mesh " + mesh,
                        (clip.empty() ? "" : "animation=" + clip + "&") + "time=" + time + "&" + view,
                        "--preset " + preset + " --mesh " + mesh +
                            (clip.empty() ? "" : " --animation " + clip) + " --time " + time + " --eye " +
                            eye + " --target " + target + " --fov " + fov + " --size 160x160",
                        !unlit(preset),
                        ""};
    };
    std::vector<PageCase> cases;
    for (const std::string time : {"0.5", "1.25"})
        for (const std::string preset : {"leopard", "silky-fur"})
            cases.push_back(
                posed(preset + "-tube-" + time, preset, "tube.gltf", "Bend", time, "2.5,1.5,2.5", "0,1,0"));
    // From outside the prop's bounds (40 wide). Inside them both plan the
    // shells from the furred tube's bounds alone (nothing added; the core's
    // CloseUp.ABarePropAroundTheEyeAddsNoShells), but there the page and
    // fur render part at the tube's silhouettes over the white prop (35.6 dB
    // from 2.5,1.5,2.5, where the tube alone measures 63.5; the clip planes,
    // fitted to every part, put the near plane at far / 1e4 there: not
    // traced further).
    for (const std::string preset : {"leopard", "silky-fur"})
        cases.push_back(
            posed(preset + "-stand", preset, "stand.gltf", "Bend", "0.5", "24,20,24", "0,0.8,0", "6"));
    for (const std::string preset : {"moss", "velvet-plush"})
        cases.push_back(posed(preset + "-plane", preset, "plane.gltf", "Ripple", "0.7", "0,2,2", "0,0,0"));
    // Up close the core adds shells to Leopard's 20 (fur render --stats
    // says so), blended in half float: the page plans and blends them alike
    // (shell_plan.js, FurLinearFrame).
    // The motion bend: the strands lag behind the surface (the page takes
    // the pose 1/30 s before from the mixer, as the core from the clip).
    for (const std::string id : {"leopard", "silky-fur"}) {
        const std::string file = presetFile(dir, id, id + "-motion", [](fur::Preset& p) {
            p.motion.strength = 0.4;
            p.motion.maxBend = 6.0;
        });
        PageCase moving = posed(id + "-motion", file, "tube.gltf", "Bend", "0.5", "2.5,1.5,2.5", "0,1,0");
        moving.lit = !unlit(id);
        moving.stats = "+motion";
        cases.push_back(moving);
    }
    // Turned on the turntable (the core's model; the page's parent of the
    // file's scene): the sway still in the file's space.
    PageCase turned =
        posed("leopard-tube-yaw", "leopard", "tube.gltf", "Bend", "0.5", "2.5,1.5,2.5", "0,1,0");
    turned.query += "&yaw=0.6";
    turned.renderArgs += " --yaw 0.6";
    cases.push_back(turned);
    PageCase close = posed("leopard-close", "leopard", "box", "", "0", "25,0,35", "0,0,0");
    close.stats = "close-up: shells added";
    cases.push_back(close);
    expectPagesDrawAsFurRender(dir, cases, 160u * 160u / 20u);
}
