// The fur command-line tool, run as a user would run it.

#include "cli_run.hpp"

#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_io.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <utility>
#include <vector>

using testing::HasSubstr;
using testing::Not;

namespace {

using furtest::CliRun;
using furtest::expectFailure;
using furtest::runFur;

// A CSV line's cells (no quoting: the bench's files have none).
std::vector<std::string> csvCells(const std::string& line)
{
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');)
        cells.push_back(c);
    return cells;
}

std::string presetFile(const char* id)
{
    return std::string(FUR_SOURCE_DIR) + "/presets/" + id + ".json";
}

// Fraction of pixels that differ from the background grey 0.3.
double coverage(const fur::Image& im)
{
    std::size_t n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            n += std::abs(im.at(x, y, 0) - 0.3f) + std::abs(im.at(x, y, 1) - 0.3f) > 0.02f;
    return double(n) / (double(im.width) * im.height);
}

// A small glTF (a tetrahedron-like pyramid, embedded buffer) 3 units wide
// and far from the origin, so automatic framing is needed to see it.
void writePyramidGltf(const std::string& path)
{
    // 4 positions (float3) then 12 indices (u16), base64 of the raw bytes.
    const float positions[] = {1000, 1000, 0, 1003, 1000, 0, 1000, 1003, 0, 1001, 1001, 3};
    const std::uint16_t indices[] = {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3};
    std::string bytes(reinterpret_cast<const char*>(positions), sizeof positions);
    bytes.append(reinterpret_cast<const char*>(indices), sizeof indices);
    static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string b64;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned v = unsigned((unsigned char)bytes[i]) << 16 |
                           (i + 1 < bytes.size() ? unsigned((unsigned char)bytes[i + 1]) << 8 : 0u) |
                           (i + 2 < bytes.size() ? unsigned((unsigned char)bytes[i + 2]) : 0u);
        b64 += alphabet[(v >> 18) & 63];
        b64 += alphabet[(v >> 12) & 63];
        b64 += i + 1 < bytes.size() ? alphabet[(v >> 6) & 63] : '=';
        b64 += i + 2 < bytes.size() ? alphabet[v & 63] : '=';
    }
    furtest::writeFile(path,
                       R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[1000,1000,0],"max":[1003,1003,3]},
{"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24}],
"buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,)" +
                           b64 + R"("}]})");
}

} // namespace

TEST(Cli, RenderWithNoArgumentsWritesTheDefaultLeopard)
{
    furtest::TempDir dir;
    const CliRun r = runFur("", dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fur::Image im = fur::loadImage(dir.file("fur.png")).image;
    EXPECT_EQ(im.width, 1280);
    EXPECT_EQ(im.height, 720);
    EXPECT_GT(coverage(im), 0.15);
    EXPECT_LT(coverage(im), 0.6);
    // The centre is fur on the cube: leopard's warm tan, not the grey background.
    EXPECT_GT(im.at(640, 360, 0), im.at(640, 360, 2) + 0.1f);
}

TEST(Cli, RendersMossOnAnImportedMeshFramedAutomatically)
{
    furtest::TempDir dir;
    writePyramidGltf(dir.file("pyramid.gltf"));
    const CliRun r = runFur("render --mesh pyramid.gltf --preset '" + presetFile("moss") +
                                "' --size 320x240 --stats --out m.png",
                            dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("7 drawn / 7 authored"));
    EXPECT_THAT(r.output, HasSubstr("1 instanced"));
    EXPECT_THAT(r.output, HasSubstr("warning")) << "missing UVs are generated with a warning";
    const fur::Image im = fur::loadImage(dir.file("m.png")).image;
    EXPECT_GT(coverage(im), 0.05) << "the framed mesh fills part of the view";
    EXPECT_LT(coverage(im), 0.9);
}

TEST(Cli, RenderOptionsAreChecked)
{
    furtest::TempDir dir;
    EXPECT_EQ(runFur("render --size 0x10", dir.path()).exitCode, 2);
    EXPECT_EQ(runFur("render --shells 0", dir.path()).exitCode, 2);
    EXPECT_EQ(runFur("render --camera sideways", dir.path()).exitCode, 2);
    EXPECT_EQ(runFur("render --bogus", dir.path()).exitCode, 2);
    expectFailure("render --mesh nothere.glb", dir.path(), 1, "nothere.glb");
    expectFailure("render --preset zebra", dir.path(), 1, "leopard");
    EXPECT_EQ(runFur("nonsense", dir.path()).exitCode, 2);
    EXPECT_THAT(runFur("render --help", dir.path()).output, HasSubstr("--shells N"));
}

TEST(Cli, UnknownAndMalformedFlagsAreNamed)
{
    furtest::TempDir dir;
    // Each command line is a usage error (exit 2) whose message names every word given.
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"render --bogus", {"--bogus"}},
        {"render --size 12by9", {"--size", "12by9"}},
        {"render --eye 1,2 --target 0,0,0", {"--eye"}},
        {"render --eye 100,0,0", {"--target"}},
        {"render --time nan", {"--time", "nan"}},
        {"diff a.png b.png --scale 2", {"--scale", "--out"}},
    };
    for (const auto& [arguments, named] : cases) {
        const CliRun r = runFur(arguments, dir.path());
        EXPECT_EQ(r.exitCode, 2) << arguments;
        for (const std::string& word : named)
            EXPECT_THAT(r.output, HasSubstr(word)) << arguments;
    }
}

TEST(Cli, HelpListsExactlyTheOptionsThatParse)
{
    // Help and parsing have one definition (CLI11): every option the help
    // names is accepted, one it does not name is not.
    furtest::TempDir dir;
    const std::string help = runFur("render --help", dir.path()).output;
    for (const char* option :
         {"--preset",     "--mesh",    "--size",      "--time",        "--yaw",    "--camera",  "--eye",
          "--target",     "--fov",     "--orbit-yaw", "--orbit-pitch", "--shells", "--diffuse", "--alpha",
          "--background", "--samples", "--precision", "--reference",   "--stats",  "--out",     "--scene"})
        EXPECT_THAT(help, HasSubstr(std::string(option) + " ")) << option;
    EXPECT_EQ(runFur("render --size 32x18 --precision float --samples 2 --out p.png", dir.path()).exitCode,
              0);
    EXPECT_THAT(help, Not(HasSubstr("--quick")));
    EXPECT_EQ(runFur("render --quick", dir.path()).exitCode, 2);
}

TEST(Cli, ASceneFileDrawsAsTheFlagsItStandsForAndFlagsOverrideIt)
{
    // The walking critter lit under a stage of its own, at a fur scale, a
    // clip time, a camera and a background of its own: the scene's frame is
    // the one the same flags draw, pixel for pixel.
    furtest::TempDir dir;
    const std::string stage = R"({"format": "fur-studio-stage", "version": 1, "lights": [{"azimuth": 30,
        "elevation": 40, "colour": [1, 0.9, 0.8], "intensity": 2, "space": "world"}], "ambient": {"type":
        "hemisphere", "sky": [0.3, 0.3, 0.35], "ground": [0.1, 0.1, 0.1], "intensity": 1}})";
    furtest::writeFile(dir.file("stage.json"), stage);
    furtest::writeFile(dir.file("walk.furscene"),
                       R"({"format": "fur-studio-scene", "version": 1, "preset": "curly-wool",
                           "mesh": "critter", "furScale": 1.5, "animation": {"clip": "Walk", "time": 0.3},
                           "time": 0.3, "camera": {"eye": [60, -120, 70], "target": [0, 0, 20], "fov": 32},
                           "background": [0.2, 0.25, 0.3], "stage": )" +
                           stage + "}");
    const std::string flags = "--mesh critter --fur-scale 1.5 --animation Walk --time 0.3 --eye 60,-120,70 "
                              "--target 0,0,20 --fov 32 --background 0.2,0.25,0.3 --stage stage.json "
                              "--size 160x120";
    for (const char* preset : {"curly-wool", "cow"}) {
        SCOPED_TRACE(preset);
        const std::string own = std::string(preset) == "cow" ? " --preset cow" : "";
        ASSERT_EQ(runFur("render --scene walk.furscene --size 160x120" + own + " --out scene.png", dir.path())
                      .exitCode,
                  0);
        ASSERT_EQ(
            runFur("render --preset " + std::string(preset) + " " + flags + " --out flags.png", dir.path())
                .exitCode,
            0);
        const fur::Image scene = fur::loadImage(dir.file("scene.png")).image;
        const fur::Image byFlags = fur::loadImage(dir.file("flags.png")).image;
        EXPECT_EQ(scene.pixels, byFlags.pixels);
        std::size_t furred = 0; // pixels off the scene's background
        for (int y = 0; y < scene.height; ++y)
            for (int x = 0; x < scene.width; ++x)
                furred += std::abs(scene.at(x, y, 0) - 0.2f) + std::abs(scene.at(x, y, 2) - 0.3f) > 0.02f;
        EXPECT_GT(double(furred) / (scene.width * scene.height), 0.05) << "the critter is in view";
    }
    // Without the scene's camera the orbit frames the furred parts: another picture.
    ASSERT_EQ(runFur("render --scene walk.furscene --size 160x120 --camera orbit --out orbit.png", dir.path())
                  .exitCode,
              0);
    EXPECT_NE(fur::loadImage(dir.file("orbit.png")).image.pixels,
              fur::loadImage(dir.file("flags.png")).image.pixels);
    furtest::writeFile(dir.file("bad.furscene"), R"({"format": "fur-studio-scene", "version": 1, "preset":
        "leopard", "mesh": "critter", "animation": {"clip": "Run"}})");
    expectFailure("render --scene bad.furscene --out x.png", dir.path(), 2, "Run");
    expectFailure("render --scene missing.furscene", dir.path(), 2, "missing.furscene");
}

TEST(Cli, ReferenceRenderMatchesTheGpuRender)
{
    furtest::TempDir dir;
    const CliRun gpu = runFur("render --preset cow --size 160x90 --time 0.4 --out gpu.png", dir.path());
    ASSERT_EQ(gpu.exitCode, 0) << gpu.output;
    const CliRun cpu =
        runFur("render --preset cow --size 160x90 --time 0.4 --reference --stats --out cpu.png", dir.path());
    ASSERT_EQ(cpu.exitCode, 0) << cpu.output;
    EXPECT_THAT(cpu.output, AllOf(HasSubstr("CPU reference renderer"), HasSubstr("slower")));
    const CliRun diff = runFur("diff gpu.png cpu.png", dir.path());
    ASSERT_EQ(diff.exitCode, 0) << diff.output;
    const auto at = diff.output.find("psnr: ");
    ASSERT_NE(at, std::string::npos) << diff.output;
    EXPECT_GE(std::stod(diff.output.substr(at + 6)), 42.0) << diff.output;
    EXPECT_EQ(runFur("render --reference --samples 4", dir.path()).exitCode, 2);
    // Float blending: the reference dithers its double-precision frame as the GPU resolves its half-float
    // one.
    ASSERT_EQ(runFur("render --preset cow --size 160x90 --precision float --out gf.png", dir.path()).exitCode,
              0);
    ASSERT_EQ(
        runFur("render --preset cow --size 160x90 --precision float --reference --out cf.png", dir.path())
            .exitCode,
        0);
    const CliRun floats = runFur("diff gf.png cf.png", dir.path());
    EXPECT_GE(std::stod(floats.output.substr(floats.output.find("psnr: ") + 6)), 42.0) << floats.output;
}

TEST(Cli, CheckPassesOnThisMachineAndFailsAnImpossibleThreshold)
{
    furtest::TempDir dir;
    const CliRun ok = runFur("check --size 96x96 --presets leopard,moss", dir.path());
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    EXPECT_THAT(ok.output,
                AllOf(HasSubstr("Leopard"), HasSubstr("Moss"), HasSubstr("ok"), HasSubstr("42 dB")));
    const CliRun strict = runFur("check --size 96x96 --presets moss --threshold 150", dir.path());
    EXPECT_EQ(strict.exitCode, 1) << strict.output;
    EXPECT_THAT(strict.output, HasSubstr("BELOW THE THRESHOLD"));
    EXPECT_EQ(runFur("check --presets zebra", dir.path()).exitCode, 2);
}

TEST(Cli, ShellCountAndTextureOverrides)
{
    furtest::TempDir dir;
    ASSERT_EQ(
        runFur("texture strands --seed 9 --size 64 --param uneven=0 --out mask.png", dir.path()).exitCode, 0);
    const CliRun r =
        runFur("render --size 160x90 --shells 5 --alpha mask.png --stats --out o.png", dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("5 drawn / 20 authored"));
    EXPECT_THAT(r.output, HasSubstr("groups")) << "fewer shells than authored composite their groups";
}

TEST(Cli, ValidateReportsEachProblemOnItsOwnLine)
{
    furtest::TempDir dir;
    std::string bad = furtest::readFile(presetFile("leopard"));
    bad.replace(bad.find("\"layers\": 20"), 12, "\"layers\": -3");
    furtest::writeFile(dir.file("bad.json"), bad);
    furtest::writeFile(dir.file("syntax.json"), "{ \"format\": ");
    const CliRun good =
        runFur("validate '" + presetFile("leopard") + "' '" + presetFile("moss") + "'", dir.path());
    EXPECT_EQ(good.exitCode, 0) << good.output;
    const CliRun r = runFur("validate bad.json syntax.json '" + presetFile("cow") + "'", dir.path());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_THAT(r.output, HasSubstr("bad.json: /shells/layers: -3 is outside the allowed range [1, 256]"));
    EXPECT_THAT(r.output, HasSubstr("syntax.json: line 1"));
    EXPECT_THAT(r.output, HasSubstr("cow.json: valid"));
}

TEST(Cli, ValidateRefusesDeepNestingWithoutCrashing)
{
    // 100,000 nested arrays (200 KB) once made `fur validate` exit 139.
    furtest::TempDir dir;
    furtest::writeFile(dir.file("deep.json"), std::string(100000, '[') + std::string(100000, ']'));
    const CliRun r = runFur("validate deep.json", dir.path());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("deep.json: line 1, column 129: JSON nested deeper than 128 levels"));
}

TEST(Cli, ValidateLoadsTheTextureFilesAPresetNames)
{
    furtest::TempDir dir;
    fur::Preset p = fur::parsePreset(furtest::readFile(presetFile("leopard")), "leopard");
    p.textures.diffuse = fur::TextureSlot::fromFile("missing.png");
    fur::savePresetFile(p, dir.file("p.json"));
    const CliRun r = runFur("validate p.json", dir.path());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_THAT(r.output, HasSubstr("missing.png"));
}

TEST(Cli, ExportWritesABundleThatRendersTheSame)
{
    furtest::TempDir dir;
    const CliRun r = runFur("export timber-wolf --out bundle", dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string json = dir.file("bundle/timber-wolf.json");
    const fur::Preset exported = fur::loadPresetFile(json);
    EXPECT_EQ(exported.textures.diffuse.kind, fur::TextureSlot::Kind::File);
    EXPECT_EQ(exported.textures.diffuse.file, "diffuse.png");
    EXPECT_EQ(exported.textures.alpha.file, "alpha.png");
    EXPECT_TRUE(std::filesystem::exists(dir.file("bundle/diffuse.png")));
    EXPECT_TRUE(std::filesystem::exists(dir.file("bundle/alpha.png")));
    // The bundle looks exactly like the built-in it came from.
    ASSERT_EQ(runFur("render --preset timber-wolf --size 200x120 --out a.png", dir.path()).exitCode, 0);
    ASSERT_EQ(
        runFur("render --preset bundle/timber-wolf.json --size 200x120 --out b.png", dir.path()).exitCode, 0);
    EXPECT_EQ(fur::loadImage(dir.file("a.png")).image.pixels, fur::loadImage(dir.file("b.png")).image.pixels);
}

TEST(Cli, InfoDescribesMeshesAndRejectsBadOnes)
{
    furtest::TempDir dir;
    const CliRun box = runFur("info box", dir.path());
    ASSERT_EQ(box.exitCode, 0) << box.output;
    // Six faces of 10 x 10 quads, 11 x 11 vertices each (shapes_test.cpp says why not the demo's 720).
    EXPECT_THAT(box.output, HasSubstr("vertices:   " + std::to_string(6 * 11 * 11)));
    EXPECT_THAT(box.output, HasSubstr("triangles:  1200"));
    writePyramidGltf(dir.file("pyramid.gltf"));
    const CliRun pyramid = runFur("info pyramid.gltf", dir.path());
    ASSERT_EQ(pyramid.exitCode, 0) << pyramid.output;
    EXPECT_THAT(pyramid.output, HasSubstr("triangles:  4"));
    EXPECT_THAT(pyramid.output, HasSubstr("(1000, 1000, 0) .. (1003, 1003, 3)"));
    furtest::writeFile(dir.file("broken.glb"), "glTF\x02\x00\x00\x00garbage");
    const CliRun broken = runFur("info broken.glb", dir.path());
    EXPECT_NE(broken.exitCode, 0);
    EXPECT_THAT(broken.output, HasSubstr("broken.glb"));
}

TEST(Cli, TextureIsDeterministicForASeed)
{
    furtest::TempDir dir;
    ASSERT_EQ(runFur("texture leopard --seed 4 --size 64 --out a.png", dir.path()).exitCode, 0);
    ASSERT_EQ(runFur("texture leopard --seed 4 --size 64 --out b.png", dir.path()).exitCode, 0);
    ASSERT_EQ(runFur("texture leopard --seed 5 --size 64 --out c.png", dir.path()).exitCode, 0);
    const auto a = fur::loadImage(dir.file("a.png")).image;
    EXPECT_EQ(a.width, 64);
    EXPECT_EQ(a.pixels, fur::loadImage(dir.file("b.png")).image.pixels);
    EXPECT_NE(a.pixels, fur::loadImage(dir.file("c.png")).image.pixels);
    EXPECT_EQ(runFur("texture zebra --out z.png", dir.path()).exitCode, 2);
    EXPECT_THAT(runFur("texture --list", dir.path()).output, HasSubstr("strands"));
}

TEST(Cli, BenchBreakdownTimesEachVariationOfTheDemoFrameAndCountsWhatItDraws)
{
    furtest::TempDir dir;
    const CliRun r = runFur(
        "bench --breakdown --frames 1 --presets moss,lit-moss --size 320x180 --out results", dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::istringstream lines(furtest::readFile(dir.file("results/breakdown.csv")));
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header,
              "preset,variation,median_ms,main_cpu_ms,all_cpu_ms,shell_fragments,triangles,psnr_to_drawn");
    std::map<std::string, std::vector<std::string>> rows, lit;
    for (std::string line; std::getline(lines, line);) {
        const std::vector<std::string> cells = csvCells(line);
        ASSERT_EQ(cells.size(), 8u) << line;
        for (int i : {2, 3, 4})
            EXPECT_GT(std::stod(cells[std::size_t(i)]), 0.0) << line;
        EXPECT_LE(std::stod(cells[3]), std::stod(cells[4])) << "the calling thread is one of all: " << line;
        (cells[0] == "Moss" ? rows : lit)[cells[1]] = cells;
    }
    ASSERT_EQ(rows.size(), 7u);
    // A lit preset also without its key light's shadow and without each of
    // the fur's shadow passes: the shells write the same fragments, and the
    // shadow shows in the frame as drawn.
    ASSERT_EQ(lit.size(), 11u);
    for (const char* row :
         {"no shadows", "no fur shadow start", "no fur shadow coverage", "neither fur shadow pass"})
        EXPECT_EQ(lit[row][5], lit["as drawn"][5]) << row;
    EXPECT_LT(std::stod(lit["no shadows"][7]), 60.0);
    const auto fragments = [&](const char* row) { return std::stoll(rows[row][5]); };
    const auto triangles = [&](const char* row) { return std::stoll(rows[row][6]); };
    EXPECT_EQ(rows["as drawn"][7], "inf");
    // Clipping the hidden shells changes no pixel and no fragment written.
    EXPECT_EQ(rows["hidden shells drawn"][7], "inf");
    EXPECT_EQ(fragments("hidden shells drawn"), fragments("as drawn"));
    EXPECT_LE(fragments("back faces culled"), fragments("as drawn"));
    EXPECT_GT(fragments("no depth test"), fragments("as drawn")) << "the box hides some shell fragments";
    EXPECT_LT(std::stod(rows["no texture reads"][7]), 30.0) << "the ramp's colour alone is another image";
    // The box has 6 faces of n x n quads, drawn once as the base and once per
    // shell (Moss: 7).
    for (const auto& [row, n] :
         {std::pair{"as drawn", 10LL}, {"box of 4 segments", 4LL}, {"box of 20 segments", 20LL}})
        EXPECT_EQ(triangles(row), 6 * 2 * n * n * 8) << row;
    EXPECT_THAT(furtest::readFile(dir.file("results/breakdown.md")),
                HasSubstr("| Moss | back faces culled |"));
}

TEST(Cli, BenchQuickWritesTableCsvAndPlot)
{
    furtest::TempDir dir;
    // Under the sanitizers the bench runs at a quarter of --quick's pixels (its CPU
    // reference frames are most of the time, three times slower there): every row
    // and file as at 640 x 360, its memory checked. The LOD rule's look is a claim
    // at 640 x 360 (docs/benchmarks.md) and is checked only there.
#ifdef FUR_SANITIZED
    const bool atQuickSize = false;
    const CliRun r = runFur("bench --quick --frames 1 --size 320x180 --out results", dir.path());
#else
    const bool atQuickSize = true;
    const CliRun r = runFur("bench --quick --frames 1 --out results", dir.path());
#endif
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("[1/"));
    const std::string csv = furtest::readFile(dir.file("results/results.csv"));
    std::istringstream lines(csv);
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header,
              "preset,distance,fur_depth_px,shells,authored,adaptive,median_ms,min_ms,max_ms,rmse,psnr_db,"
              "ssim,psnr_cpu_db,psnr_float_db,prefiltered,psnr_authored_db,stacked");
    int rows = 0, authored = 0, adaptive = 0, floatBetterAt64 = 0, prefiltered = 0, adaptivePrefiltered = 0,
        stacked = 0;
    for (std::string line; std::getline(lines, line); ++rows) {
        const std::vector<std::string> cells = csvCells(line);
        ASSERT_EQ(cells.size(), 17u) << line;
        for (int i : {2, 6, 7, 8, 9, 10, 11}) {
            const double v = std::stod(cells[std::size_t(i)]);
            EXPECT_TRUE(std::isfinite(v)) << line;
            EXPECT_GE(v, 0.0) << line;
        }
        if (cells[4] == "1") {
            ++authored;
            EXPECT_GT(std::stod(cells[12]), 30.0) << "GPU against the CPU reference: " << line;
        }
        adaptive += cells[5] == "1";
        prefiltered += cells[14] == "1";
        adaptivePrefiltered += cells[5] == "1" && cells[14] == "1";
        if (cells[16] == "1") {
            stacked += cells[5] != "1";
            EXPECT_EQ(cells[14], "1") << "stacked layers are prefiltered: " << line;
            EXPECT_GE(std::stoi(cells[3]), 2) << "one layer is not stacked: " << line;
        }
        if (cells[5] == "1" || cells[14] == "1") {
            // One prefiltered shell near is far from the look; the rule's choice keeps it.
            if (atQuickSize || cells[5] != "1") {
                EXPECT_GT(std::stod(cells[15]), cells[5] == "1" ? 45.0 : 20.0)
                    << "against the authored frame: " << line;
            }
            EXPECT_EQ(cells[13], "") << "no float blending row: " << line;
        } else {
            EXPECT_EQ(cells[15], "") << line;
            EXPECT_GT(std::stod(cells[13]), 25.0) << "float blending against 256 shells: " << line;
            // 64 faint shells each rounded to 1/255 lose to the same shells blended in half float.
            floatBetterAt64 += cells[3] == "64" && std::stod(cells[13]) > std::stod(cells[10]);
        }
    }
    EXPECT_EQ(floatBetterAt64, 2 * 3);
    // Leopard and Moss, three distances, shell counts 4/16/64, half the authored count, the
    // authored count, 1 and 3 prefiltered shells, the 3 stacked, and the adaptive one.
    EXPECT_EQ(rows, 2 * 3 * 9);
    EXPECT_EQ(authored, 6);
    EXPECT_EQ(adaptive, 6);
    EXPECT_EQ(prefiltered - adaptivePrefiltered, 2 * 3 * 3);
    // The 3 stacked per view (the rule's choices, stacked or not, are the adaptive rows).
    EXPECT_EQ(stacked, 2 * 3);
    // At 640 x 360 the far view's fur is about 2 px deep (1 px at 320 x 180): the rule prefilters it.
    EXPECT_GE(adaptivePrefiltered, 2);
    const std::string md = furtest::readFile(dir.file("results/results.md"));
    EXPECT_THAT(md, HasSubstr("llvmpipe"));
    EXPECT_THAT(md, HasSubstr("| yes |")) << "one draw per shell gives the same image";
    EXPECT_THAT(md, HasSubstr("| ratio | shell pass ns/fragment | pass ratio |"));
    EXPECT_THAT(md, HasSubstr("adaptive shell count against the authored count"));
    EXPECT_THAT(md, HasSubstr("## Prefiltered shells"));
    EXPECT_THAT(md, HasSubstr("| keeps the look |"));
    EXPECT_THAT(
        md, HasSubstr("| largest speed-up | rule ms (in turn) | one shell ms (in turn) | rule / floor |"));
    // The frame's floor: one row per preset and distance, every time finite
    // and positive; the rule's choice and one shell timed in turn among them.
    std::istringstream floorLines(furtest::readFile(dir.file("results/floors.csv")));
    std::getline(floorLines, header);
    EXPECT_EQ(header, "preset,distance,authored_ms,no_shells_ms,one_shell_ms,rule_ms,rule_one_shell_ms");
    int floorRows = 0;
    for (std::string line; std::getline(floorLines, line); ++floorRows) {
        const std::vector<std::string> cells = csvCells(line);
        ASSERT_EQ(cells.size(), 7u) << line;
        for (int i : {2, 3, 4, 5, 6}) {
            const double v = std::stod(cells[std::size_t(i)]);
            EXPECT_TRUE(std::isfinite(v) && v > 0.0) << line;
        }
    }
    EXPECT_EQ(floorRows, 2 * 3);
    // Skinning's cost: one row, the skinned frame matching the reference.
    std::istringstream skinLines(furtest::readFile(dir.file("results/skin.csv")));
    std::getline(skinLines, header);
    EXPECT_EQ(header, "preset,triangles,shells,static_ms,skinned_ms,ratio,psnr_cpu_db");
    std::string skinRow;
    ASSERT_TRUE(std::getline(skinLines, skinRow));
    const std::vector<std::string> skinCells = csvCells(skinRow);
    ASSERT_EQ(skinCells.size(), 7u) << skinRow;
    EXPECT_GT(std::stoi(skinCells[1]), 9000) << skinRow;
    EXPECT_GT(std::stod(skinCells[3]), 0.0) << skinRow;
    EXPECT_GT(std::stod(skinCells[4]), 0.0) << skinRow;
    EXPECT_GT(std::stod(skinCells[6]), 42.0) << "skinned GPU against the CPU reference: " << skinRow;
    EXPECT_THAT(md, HasSubstr("## Skinned against static"));
    // Fins: one row per preset and distance; the band is where they changed
    // pixels (some, not the whole frame), the frame with fins matches the
    // reference, and the fin pass costs time.
    std::istringstream finLines(furtest::readFile(dir.file("results/fins.csv")));
    std::getline(finLines, header);
    EXPECT_EQ(header, "preset,distance,shells,strength,fade,band_share,psnr_without_db,psnr_with_db,"
                      "psnr_with_to_fins_db,without_ms,with_ms,ratio,psnr_cpu_db");
    int finRows = 0;
    for (std::string line; std::getline(finLines, line); ++finRows) {
        const std::vector<std::string> cells = csvCells(line);
        ASSERT_EQ(cells.size(), 13u) << line;
        EXPECT_EQ(std::stod(cells[3]), 0.5) << "the bench's fins for a demo preset: " << line;
        const double band = std::stod(cells[5]);
        EXPECT_GT(band, 0.0) << line;
        EXPECT_LT(band, 0.5) << line;
        for (int i : {6, 7, 8})
            EXPECT_GT(std::stod(cells[std::size_t(i)]), 15.0) << line;
        EXPECT_GT(std::stod(cells[9]), 0.0) << line;
        EXPECT_GT(std::stod(cells[10]), 0.0) << line;
        EXPECT_GT(std::stod(cells[12]), 40.0) << "fins on the GPU against the CPU reference: " << line;
    }
    EXPECT_EQ(finRows, 2 * 3);
    EXPECT_THAT(md, HasSubstr("## Fins in the silhouette band"));
    // Where a shell fragment's time goes: ten probes per preset, the frame
    // as drawn first (its own image), each timed and counted.
    std::istringstream probeLines(furtest::readFile(dir.file("results/probes.csv")));
    std::getline(probeLines, header);
    EXPECT_EQ(header, "preset,probe,ms,drawn_ms,shell_fragments,ns_per_fragment,fill_ratio,psnr_to_drawn_db");
    int probeRows = 0;
    for (std::string line; std::getline(probeLines, line); ++probeRows) {
        const std::vector<std::string> cells = csvCells(line);
        ASSERT_EQ(cells.size(), 8u) << line;
        for (int i : {2, 3, 5, 6})
            EXPECT_GT(std::stod(cells[std::size_t(i)]), 0.0) << line;
        EXPECT_GT(std::stoll(cells[4]), 0) << line;
        if (cells[1] == "as drawn") {
            EXPECT_EQ(cells[7], "inf") << line;
        }
        if (cells[1] == "hidden shells drawn") {
            EXPECT_GT(std::stod(cells[7]), 80.0) << "the clipped shells lay behind the box: " << line;
        }
        if (cells[1] == "two reads (unpacked)") {
            EXPECT_EQ(cells[7], "inf") << "one packed read gives the two reads' pixels: " << line;
        }
        if (cells[1] == "no texture reads") {
            EXPECT_LT(std::stod(cells[7]), 40.0) << "the reads are gone from the image: " << line;
        }
    }
    EXPECT_EQ(probeRows, 2 * 10);
    EXPECT_THAT(md, HasSubstr("## Where a shell fragment's time goes"));
    // Close-ups: one row per preset; Leopard's fur in that view is more
    // than 4 px deep for each of its 20 shells: the rule adds some, each
    // frame timed, each image near the converged one.
    std::istringstream closeLines(furtest::readFile(dir.file("results/closeup.csv")));
    std::getline(closeLines, header);
    EXPECT_EQ(
        header,
        "preset,fur_depth_px,authored,rule_shells,authored_ms,rule_ms,ratio,psnr_authored_db,psnr_rule_db");
    int closeRows = 0;
    for (std::string line; std::getline(closeLines, line); ++closeRows) {
        const std::vector<std::string> cells = csvCells(line);
        ASSERT_EQ(cells.size(), 9u) << line;
        const int authoredShells = std::stoi(cells[2]), ruleShells = std::stoi(cells[3]);
        EXPECT_GE(ruleShells, authoredShells) << line;
        if (cells[0] == "Leopard") {
            EXPECT_GT(std::stod(cells[1]), 4.0 * authoredShells) << line;
            EXPECT_GT(ruleShells, authoredShells) << line;
        }
        for (int i : {4, 5, 6})
            EXPECT_GT(std::stod(cells[std::size_t(i)]), 0.0) << line;
        for (int i : {7, 8})
            EXPECT_GT(std::stod(cells[std::size_t(i)]), 25.0) << line;
    }
    EXPECT_EQ(closeRows, 2);
    EXPECT_THAT(md, HasSubstr("## Close-ups add shells"));
    // The tiled slots' layouts: one row per preset, each frame timed above
    // the frame without shells, the triplanar frame matching the reference.
    std::istringstream projectionLines(furtest::readFile(dir.file("results/projection.csv")));
    std::getline(projectionLines, header);
    EXPECT_EQ(header, "preset,tile_cm,no_shells_ms,per_uv_ms,by_size_ms,triplanar_ms,pass_ratio_to_by_size,"
                      "pass_ratio_to_per_uv,psnr_cpu_db");
    int projectionRows = 0;
    for (std::string line; std::getline(projectionLines, line); ++projectionRows) {
        const std::vector<std::string> cells = csvCells(line);
        ASSERT_EQ(cells.size(), 9u) << line;
        for (int i : {1, 2, 3, 4, 5, 6, 7})
            EXPECT_GT(std::stod(cells[std::size_t(i)]), 0.0) << line;
        EXPECT_GT(std::stod(cells[8]), 35.0) << "triplanar on the GPU against the CPU reference: " << line;
    }
    EXPECT_EQ(projectionRows, 2);
    EXPECT_THAT(md, HasSubstr("## Tiled slots per UV, by real size and triplanar"));
    // Self-shadowing: two rows per preset (3 lights, then 1), near, each
    // frame timed, the self-shadowed one under one light matching the
    // reference's trace.
    std::istringstream shadowLines(furtest::readFile(dir.file("results/selfshadow.csv")));
    std::getline(shadowLines, header);
    EXPECT_EQ(header, "preset,distance,lights,lit_ms,self_shadowed_ms,ratio,psnr_cpu_db");
    int shadowRows = 0;
    for (std::string line; std::getline(shadowLines, line); ++shadowRows) {
        const std::vector<std::string> cells = csvCells(line);
        ASSERT_EQ(cells.size(), 7u) << line;
        EXPECT_EQ(cells[1], "near") << line;
        EXPECT_EQ(cells[2], shadowRows % 2 == 0 ? "3" : "1") << line;
        for (int i : {3, 4, 5})
            EXPECT_GT(std::stod(cells[std::size_t(i)]), 0.0) << line;
        if (cells[2] == "1") {
            EXPECT_GT(std::stod(cells[6]), 35.0)
                << "self-shadowed on the GPU against the CPU reference: " << line;
        } else {
            EXPECT_EQ(cells[6], "nan") << "the reference's trace is checked under one light: " << line;
        }
    }
    EXPECT_EQ(shadowRows, 2 * 2);
    EXPECT_THAT(md, HasSubstr("## Self-shadowing"));
    const fur::Image plot = fur::loadImage(dir.file("results/time-vs-error.png")).image;
    EXPECT_GT(plot.width, 100);
}

TEST(Cli, DiffPrintsTheMetrics)
{
    furtest::TempDir dir;
    ASSERT_EQ(runFur("texture leopard --seed 1 --size 32 --out a.png", dir.path()).exitCode, 0);
    ASSERT_EQ(runFur("texture leopard --seed 2 --size 32 --out b.png", dir.path()).exitCode, 0);
    ASSERT_EQ(runFur("texture leopard --seed 2 --size 16 --out small.png", dir.path()).exitCode, 0);
    const CliRun same = runFur("diff a.png a.png", dir.path());
    EXPECT_EQ(same.exitCode, 0) << same.output;
    EXPECT_THAT(same.output, HasSubstr("psnr: inf dB"));
    const CliRun other = runFur("diff a.png b.png --out d.png --scale 4", dir.path());
    EXPECT_EQ(other.exitCode, 0) << other.output;
    EXPECT_THAT(other.output, HasSubstr("ssim:"));
    EXPECT_TRUE(std::filesystem::exists(dir.file("d.png")));
    const CliRun sizes = runFur("diff a.png small.png", dir.path());
    EXPECT_EQ(sizes.exitCode, 1);
    EXPECT_THAT(sizes.output, HasSubstr("32x32"));
    EXPECT_EQ(runFur("diff a.png missing.png", dir.path()).exitCode, 1);
}

TEST(Cli, DiffWithABackgroundMeasuresOnlyTheFurPixels)
{
    // 10 x 10 pixels of the background 0.2 (51/255, exact in 8 bits). Pixel
    // (1, 0) is 0.6 in both images: fur, and equal. Pixel (2, 0) is 0.2 in
    // the first and has red 0.4 in the second: fur, 0.2 apart in one channel.
    // Over those 2 pixels' 6 channels the mean square is 0.04 / 6: PSNR
    // 10 log10(150) = 21.76 dB; over the whole frame's 300, 10 log10(7500) =
    // 38.75 dB. The largest channel difference of the two pixels: 0 and
    // 51/255; the 99.9th percentile (nearest rank 2 of 2) is 51/255.
    furtest::TempDir dir;
    fur::Image a(10, 10, 4);
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        a.pixels[i] = i % 4 == 3 ? 1.0f : 51.0f / 255.0f;
    for (int c = 0; c < 3; ++c)
        a.at(1, 0, c) = 153.0f / 255.0f;
    fur::Image b = a;
    b.at(2, 0, 0) = 102.0f / 255.0f;
    fur::writePng(a, dir.file("a.png"));
    fur::writePng(b, dir.file("b.png"));
    const CliRun r = runFur("diff a.png b.png --background 0.2,0.2,0.2", dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("psnr: 38.75 dB"));
    EXPECT_THAT(r.output, HasSubstr("fur-pixels: 2\n"));
    EXPECT_THAT(r.output, HasSubstr("fur-psnr: 21.76 dB"));
    EXPECT_THAT(r.output, HasSubstr("fur-p99.9: 51.0/255"));
    // Without the flag, no fur-pixel figures; a colour past [0, 1], or not
    // three values, is a usage error.
    EXPECT_THAT(runFur("diff a.png b.png", dir.path()).output, Not(HasSubstr("fur-psnr")));
    expectFailure("diff a.png b.png --background 0.2,2,0.2", dir.path(), 2, "--background");
    expectFailure("diff a.png b.png --background 0.2,0.2", dir.path(), 2, "--background");
}

TEST(Cli, StageFlagsLightALitPresetAndBadOnesAreNamed)
{
    furtest::TempDir dir;
    const auto render = [&](const std::string& flags, const std::string& out) {
        const CliRun r = runFur(
            "render --preset silky-fur --mesh sphere --size 96x96 " + flags + " --out " + out, dir.path());
        EXPECT_EQ(r.exitCode, 0) << flags << ": " << r.output;
        return fur::loadImage(dir.file(out)).image;
    };
    const fur::Image standard = render("", "default.png");
    // One light from the camera's side against one from behind.
    const fur::Image front = render("--light 0,20,1.5", "front.png");
    const fur::Image back = render("--light 180,20,1.5", "back.png");
    EXPECT_NE(front.pixels, standard.pixels);
    EXPECT_NE(front.pixels, back.pixels);
    // A stage file gives the same image as the same lights on the command line.
    furtest::writeFile(dir.file("stage.json"), R"({"format": "fur-studio-stage", "version": 1,
        "lights": [{"azimuth": 0, "elevation": 20, "colour": [1, 1, 1], "intensity": 1.5, "space": "world"}],
        "ambient": {"type": "hemisphere", "sky": [0.36, 0.4, 0.46], "ground": [0.2, 0.18, 0.16], "intensity": 1}})");
    EXPECT_EQ(render("--stage stage.json", "file.png").pixels, front.pixels);
    // An environment replaces the ambient.
    fur::Image sky(32, 16, 3);
    for (float& v : sky.pixels)
        v = 3.0f;
    fur::writeImage(sky, dir.file("sky.exr"));
    EXPECT_NE(render("--stage stage.json --environment sky.exr", "env.png").pixels, front.pixels);
    // The look: the flags grade the frame as the same fields of a stage file do.
    const fur::Image graded = render("--stage stage.json --exposure 1 --tone-mapping filmic", "graded.png");
    EXPECT_NE(graded.pixels, front.pixels);
    furtest::writeFile(dir.file("graded.json"), R"({"format": "fur-studio-stage", "version": 1,
        "lights": [{"azimuth": 0, "elevation": 20, "colour": [1, 1, 1], "intensity": 1.5, "space": "world"}],
        "ambient": {"type": "hemisphere", "sky": [0.36, 0.4, 0.46], "ground": [0.2, 0.18, 0.16], "intensity": 1},
        "exposure": 1, "toneMapping": "filmic"})");
    EXPECT_EQ(render("--stage graded.json", "graded-file.png").pixels, graded.pixels);
    expectFailure("render --exposure 9 --out x.png", dir.path(), 1, "--exposure");
    expectFailure("render --tone-mapping aces --out x.png", dir.path(), 1, "--tone-mapping");
    // The environment behind the fur and turned: the flags as a stage file's fields.
    fur::Image halves(32, 16, 3);
    for (int y = 0; y < halves.height; ++y)
        for (int x = 0; x < halves.width; ++x)
            for (int c = 0; c < 3; ++c)
                halves.at(x, y, c) = x < 16 ? 0.8f : 0.1f;
    fur::writeImage(halves, dir.file("halves.exr"));
    const fur::Image shown = render("--environment halves.exr --backdrop environment", "shown.png");
    const fur::Image turned =
        render("--environment halves.exr --backdrop blurred --environment-rotation 90", "turned.png");
    EXPECT_NE(shown.pixels, render("--environment halves.exr", "hidden.png").pixels);
    EXPECT_NE(turned.pixels, shown.pixels);
    furtest::writeFile(dir.file("turned.json"), R"({"format": "fur-studio-stage", "version": 1,
        "lights": [{"azimuth": -40, "elevation": 35, "colour": [1, 0.96, 0.9], "intensity": 1, "space": "camera",
                    "shadows": true},
                   {"azimuth": 60, "elevation": 10, "colour": [0.85, 0.9, 1], "intensity": 0.35, "space": "camera"},
                   {"azimuth": 170, "elevation": 30, "colour": [1, 1, 1], "intensity": 0.8, "space": "camera"}],
        "ambient": {"type": "environment", "file": "halves.exr", "intensity": 1, "rotation": 90},
        "backdrop": "blurred environment"})");
    EXPECT_EQ(render("--stage turned.json", "turned-file.png").pixels, turned.pixels);
    expectFailure("render --backdrop environment --out x.png", dir.path(), 1, "give --environment");
    expectFailure("render --environment halves.exr --backdrop sky --out x.png", dir.path(), 1, "--backdrop");
    expectFailure("render --environment halves.exr --environment-rotation 400 --out x.png", dir.path(), 1,
                  "--environment-rotation");
    expectFailure("render --environment-rotation 10 --out x.png", dir.path(), 1, "turns an environment");
    // The body's shadows: the flag as the lights' field in a stage file, and
    // the map's size; the light behind and to the side leaves the near fur in shadow.
    const fur::Image unshadowed = render("--light 120,10,2", "unshadowed.png");
    const fur::Image shadowed = render("--light 120,10,2 --shadows on", "shadowed.png");
    EXPECT_NE(shadowed.pixels, unshadowed.pixels);
    EXPECT_EQ(render("--light 120,10,2 --shadows off", "off.png").pixels, unshadowed.pixels);
    furtest::writeFile(dir.file("shadowed.json"), R"({"format": "fur-studio-stage", "version": 1,
        "lights": [{"azimuth": 120, "elevation": 10, "colour": [1, 1, 1], "intensity": 2, "space": "world",
                    "shadows": true}],
        "ambient": {"type": "hemisphere", "sky": [0.36, 0.4, 0.46], "ground": [0.2, 0.18, 0.16], "intensity": 1}})");
    EXPECT_EQ(render("--stage shadowed.json", "shadowed-file.png").pixels, shadowed.pixels);
    EXPECT_NE(render("--stage shadowed.json --shadow-map-size 256", "coarse.png").pixels, shadowed.pixels);
    expectFailure("render --shadows yes --out x.png", dir.path(), 1, "--shadows");
    expectFailure("render --shadow-map-size 100 --out x.png", dir.path(), 1, "--shadow-map-size");
    // An unlit preset does not see the stage.
    ASSERT_EQ(runFur("render --preset moss --size 96x96 --out m1.png", dir.path()).exitCode, 0);
    ASSERT_EQ(runFur("render --preset moss --size 96x96 --light 180,20,3 --out m2.png", dir.path()).exitCode,
              0);
    EXPECT_EQ(fur::loadImage(dir.file("m1.png")).image.pixels,
              fur::loadImage(dir.file("m2.png")).image.pixels);

    expectFailure("render --light 0,95,1 --out x.png", dir.path(), 1, "--light");
    expectFailure("render --light 0,95,1 --out x.png", dir.path(), 1, "elevation");
    expectFailure("render --light 0,0,1 --light 1,0,1 --light 2,0,1 --light 3,0,1 --light 4,0,1", dir.path(),
                  1, "at most 4");
    furtest::writeFile(dir.file("bad-stage.json"),
                       R"({"format": "fur-studio-stage", "version": 1, "lights": [],
        "ambient": {"type": "environment", "file": "nothere.hdr", "intensity": 1}})");
    expectFailure("render --stage bad-stage.json", dir.path(), 1, "nothere.hdr");
    expectFailure("render --environment stage.json", dir.path(), 1, "stage.json");
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));
}

TEST(Cli, ExportCarriesTheShadingBlock)
{
    furtest::TempDir dir;
    const CliRun r = runFur("export velvet-plush --out bundle", dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fur::Preset exported = fur::loadPresetFile(dir.file("bundle/velvet-plush.json"));
    EXPECT_EQ(exported.shading, fur::findBuiltinPreset("velvet-plush")->shading);
    EXPECT_THAT(furtest::readFile(dir.file("bundle/velvet-plush.json")), HasSubstr("\"shading\""));
}

TEST(Cli, ACharacterOnItsPlatformGetsFurOnItsBodyAtTheBodysFittedScale)
{
    furtest::TempDir dir;
    furtest::CylinderOptions withPlatform;
    withPlatform.platform = true;
    furtest::writeBendingCylinder(dir.file("tube.gltf"));
    furtest::writeBendingCylinder(dir.file("stand.gltf"), withPlatform);
    const CliRun alone = runFur("info tube.gltf", dir.path());
    EXPECT_THAT(alone.output, HasSubstr("fur:        on every part by default"));
    const CliRun info = runFur("info stand.gltf", dir.path());
    ASSERT_EQ(info.exitCode, 0) << info.output;
    EXPECT_THAT(info.output, HasSubstr("fur:        on the skinned parts by default; bare: 'Platform'"));

    // The fitted scale is the tube's with or without the platform (its 40
    // units would make the fur 20 times as long), and the platform is bare.
    const auto scaleOf = [](const std::string& output) {
        const std::size_t at = output.find("fur scale:  ");
        return at == std::string::npos ? -1.0 : std::stod(output.substr(at + 12));
    };
    const CliRun tube = runFur("render --mesh tube.gltf --size 64x64 --stats --out a.png", dir.path());
    const CliRun stand = runFur("render --mesh stand.gltf --size 64x64 --stats --out b.png", dir.path());
    ASSERT_EQ(stand.exitCode, 0) << stand.output;
    EXPECT_GT(scaleOf(tube.output), 0.0);
    EXPECT_DOUBLE_EQ(scaleOf(stand.output), scaleOf(tube.output)) << stand.output;
    EXPECT_THAT(stand.output, HasSubstr("parts:      1 of 2"));
    // Fur on everything asked for by name: the file's own sphere again.
    const CliRun both = runFur(
        "render --mesh stand.gltf --size 64x64 --stats --fur-on Body,Platform --out c.png", dir.path());
    EXPECT_GT(scaleOf(both.output), 10.0 * scaleOf(tube.output)) << both.output;
}

TEST(Cli, InfoListsEachPartsUvIslandsByTheirSizeOnTheSurface)
{
    // The plane: 50 x 50 preset units over the unit square of UV, at the
    // built-in shapes' fur scale of 1.
    furtest::TempDir dir;
    const CliRun plane = runFur("info plane", dir.path());
    ASSERT_EQ(plane.exitCode, 0) << plane.output;
    EXPECT_THAT(plane.output, HasSubstr("uv islands: 1 "));
    EXPECT_THAT(plane.output, HasSubstr("    mesh: 1 island: 50\n"));
    // A file's parts each on their own line, the bare one said to be.
    furtest::CylinderOptions withPlatform;
    withPlatform.platform = true;
    furtest::writeBendingCylinder(dir.file("stand.gltf"), withPlatform);
    const CliRun stand = runFur("info stand.gltf", dir.path());
    ASSERT_EQ(stand.exitCode, 0) << stand.output;
    EXPECT_THAT(stand.output, HasSubstr("uv islands: 2 "));
    EXPECT_THAT(stand.output, HasSubstr("    'Body': 1 island: "));
    EXPECT_THAT(stand.output, HasSubstr("    'Platform': 1 island (bare by default): "));
}

TEST(Cli, RendersAnyFrameOfAnAnimatedMeshAndListsItsRig)
{
    furtest::TempDir dir;
    furtest::writeBendingCylinder(dir.file("tube.gltf"));
    const CliRun info = runFur("info tube.gltf", dir.path());
    ASSERT_EQ(info.exitCode, 0) << info.output;
    EXPECT_THAT(info.output, HasSubstr("up axis:    +Y"));
    EXPECT_THAT(info.output, HasSubstr("'Body' / 'Tube' / (unnamed); skin 0"));
    EXPECT_THAT(info.output, HasSubstr("skin 0:     'Rig', 2 joints"));
    EXPECT_THAT(info.output, HasSubstr("clip 0:     'Bend', 2 s, 1 channels (1 rotation)"));
    EXPECT_THAT(info.output, HasSubstr("clip 2:     'Hop', 1 s, 1 channels (1 translation)"));
    furtest::writeMorphingPlane(dir.file("plane.gltf"));
    const CliRun plane = runFur("info plane.gltf", dir.path());
    EXPECT_THAT(plane.output, HasSubstr("8 morph targets"));
    EXPECT_THAT(plane.output, HasSubstr("clip 0:     'Ripple', 2 s, 1 channels (1 weights)"));

    // Two frames of the bend, by name and by index: the fur moves with it.
    const CliRun rest =
        runFur("render --mesh tube.gltf --size 96x96 --animation Bend --time 0 --out rest.png "
               "--stats",
               dir.path());
    ASSERT_EQ(rest.exitCode, 0) << rest.output;
    EXPECT_THAT(rest.output, HasSubstr("+skin"));
    ASSERT_EQ(runFur("render --mesh tube.gltf --size 96x96 --animation 0 --time 1 --out bent.png", dir.path())
                  .exitCode,
              0);
    const fur::Image a = fur::loadImage(dir.file("rest.png")).image;
    const fur::Image b = fur::loadImage(dir.file("bent.png")).image;
    EXPECT_GT(coverage(a), 0.05);
    EXPECT_NE(a.pixels, b.pixels);
    // Without --animation the same time is the rest pose (only the wind moves).
    ASSERT_EQ(runFur("render --mesh tube.gltf --size 96x96 --time 1 --out still.png", dir.path()).exitCode,
              0);
    const fur::Image still = fur::loadImage(dir.file("still.png")).image;
    EXPECT_NEAR(coverage(still), coverage(a), 0.03);
    EXPECT_NE(still.pixels, b.pixels);
    expectFailure("render --mesh tube.gltf --animation Walk", dir.path(), 2, "0 'Bend', 1 'Sway', 2 'Hop'");
    expectFailure("render --mesh box --animation 0", dir.path(), 2, "has no animations");
}

TEST(Cli, FurScaleFitsTheMeshOrTakesItsUnits)
{
    furtest::TempDir dir;
    furtest::writeTallBox(dir.file("tower.gltf"));
    const CliRun fit = runFur("render --mesh tower.gltf --size 64x64 --stats --out fit.png", dir.path());
    ASSERT_EQ(fit.exitCode, 0) << fit.output;
    // Fit: the tower's bounding sphere (radius sqrt(11) / 2) over the demo box's (25 sqrt 3).
    EXPECT_THAT(fit.output, HasSubstr("fur scale:  0.0382"));
    const CliRun real =
        runFur("render --mesh tower.gltf --size 64x64 --stats --fur-scale real --out real.png", dir.path());
    EXPECT_THAT(real.output, HasSubstr("fur scale:  0.01 "));
    const CliRun box = runFur("render --size 64x64 --stats --out box.png", dir.path());
    EXPECT_THAT(box.output, HasSubstr("fur scale:  1 "));
    expectFailure("render --mesh tower.gltf --fur-scale 0", dir.path(), 2, "fit, real or a number > 0");
    expectFailure("render --mesh tower.gltf --fur-scale huge", dir.path(), 2, "fit, real or a number > 0");
}

TEST(Cli, FurOnAndOffChooseThePartsByName)
{
    furtest::TempDir dir;
    furtest::writeTowerOnGround(dir.file("scene.gltf"));
    const CliRun info = runFur("info scene.gltf", dir.path());
    EXPECT_THAT(info.output, HasSubstr("'Ground' / 'Disc' / 'Floor'"));
    ASSERT_EQ(runFur("render --mesh scene.gltf --size 96x96 --out all.png", dir.path()).exitCode, 0);
    const CliRun off =
        runFur("render --mesh scene.gltf --size 96x96 --fur-off Floor --stats --out off.png", dir.path());
    ASSERT_EQ(off.exitCode, 0) << off.output;
    EXPECT_THAT(off.output, HasSubstr("parts:      1 of 2 without fur"));
    EXPECT_THAT(off.output, HasSubstr("draw calls: 3 (1 instanced)")); // fur's base, the floor, the shells
    ASSERT_EQ(
        runFur("render --mesh scene.gltf --size 96x96 --fur-on Tower --out on.png", dir.path()).exitCode, 0);
    const fur::Image all = fur::loadImage(dir.file("all.png")).image;
    const fur::Image offImage = fur::loadImage(dir.file("off.png")).image;
    EXPECT_NE(all.pixels, offImage.pixels);
    // Fur on the tower only is fur off the floor: the same parts.
    EXPECT_EQ(fur::loadImage(dir.file("on.png")).image.pixels, offImage.pixels);
    expectFailure("render --mesh scene.gltf --fur-off Grass", dir.path(), 2, "'Floor'");
    expectFailure("render --mesh box --fur-on Box", dir.path(), 2, "no named parts");
}

TEST(Cli, BarePartsAndAMeshSourceShowTheMaterialsTexturesDecodedOnlyWhenShown)
{
    furtest::TempDir dir;
    furtest::writeTexturedTowerOnGround(dir.file("scene.gltf"), furtest::Storage::Embedded,
                                        furtest::FloorImage::FileBeside);
    const CliRun info = runFur("info scene.gltf", dir.path());
    EXPECT_THAT(info.output, HasSubstr("material 1: 'Floor', base colour 0.5 1 1 1 x texture"));
    EXPECT_THAT(info.output, HasSubstr("floor tex.png"));
    EXPECT_THAT(info.output, HasSubstr("material 0: 'Coat', base colour 1 1 1 1 x texture (embedded"));
    const CliRun bare =
        runFur("render --mesh scene.gltf --size 96x96 --fur-off Floor --out textured.png", dir.path());
    ASSERT_EQ(bare.exitCode, 0) << bare.output;
    // A preset whose fur takes the mesh's colour: both parts' textures.
    nlohmann::ordered_json preset = nlohmann::ordered_json::parse(furtest::readFile(presetFile("leopard")));
    preset["textures"]["diffuse"] = {{"source", "mesh"}};
    furtest::writeFile(dir.file("mesh-colour.json"), preset.dump(2));
    const CliRun meshColour = runFur(
        "render --mesh scene.gltf --preset mesh-colour.json --size 96x96 --out coloured.png", dir.path());
    ASSERT_EQ(meshColour.exitCode, 0) << meshColour.output;
    EXPECT_NE(fur::loadImage(dir.file("coloured.png")).image.pixels,
              fur::loadImage(dir.file("textured.png")).image.pixels);
    // A broken floor image: fine while nothing shows it, an error naming it
    // when the bare floor or the mesh-coloured fur does.
    furtest::writeFile(dir.file("floor tex.png"), "not an image");
    EXPECT_EQ(runFur("render --mesh scene.gltf --size 96x96 --out fur.png", dir.path()).exitCode, 0);
    expectFailure("render --mesh scene.gltf --size 96x96 --fur-off Floor --out broken.png", dir.path(), 1,
                  "floor tex.png");
    expectFailure("render --mesh scene.gltf --preset mesh-colour.json --size 96x96 --out broken.png",
                  dir.path(), 1, "floor tex.png");
}
