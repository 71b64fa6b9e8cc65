// The GPU path against the CPU reference renderer, and convergence of the
// shell sampling (docs/design.md, "Accuracy and speed are measured").

#include <furtest/gl_fixture.hpp>

#include <fur/image/image_metrics.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <iostream>

using furtest::GlTest;

namespace {

// The thresholds and why: fur/reference/reference_renderer.hpp.
constexpr double kMinFurPsnrDb = fur::kReferenceFurMatchDb;
constexpr double kMaxFurP999 = fur::kReferenceFurMatchP999;
// Grouped shells walk their authored shells' texels along the view ray by
// UV derivatives, analytic in the reference and 2x2 differences on the
// GPU: at the outline a few pixels' walks differ by a texel, so their
// percentile is bounded more loosely (docs/measurements.md, "The oracle's
// threshold").
constexpr double kGroupedMaxFurP999 = 20.0 / 255.0;

} // namespace

class ReferenceMatch : public GlTest,
                       public ::testing::WithParamInterface<std::tuple<std::string, std::string>> {};

TEST_P(ReferenceMatch, GpuEqualsTheCpuReference)
{
    const auto& [presetId, shape] = GetParam();
    const fur::Preset preset = *fur::findBuiltinPreset(presetId);
    const fur::Mesh mesh = *fur::makeBuiltinShape(shape);
    load(preset, mesh);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    for (const fur::ReferenceView& v : fur::kReferenceViews) {
        SCOPED_TRACE(v.name);
        const fur::FrameParams f = fur::referenceViewFrame(v);
        const fur::Image gpu = render(f, 256, 256);
        const fur::Image cpu = fur::renderReference(preset, mesh, textures, f, 256, 256);
        const fur::ImageDifference d = fur::compareImages(gpu, cpu);
        RecordProperty(std::string(v.name) + "_psnr", std::to_string(d.psnr));
        std::cout << "[ psnr     ] " << presetId << " " << shape << " " << v.name << ": " << d.psnr
                  << " dB, ssim " << d.ssim << "\n";
        const float background[3] = {float(f.background.r), float(f.background.g), float(f.background.b)};
        const fur::FurPixelDifference fd = fur::compareFurPixels(gpu, cpu, background);
        std::cout << "[ fur-psnr ] " << presetId << " " << shape << " " << v.name << ": " << fd.within.psnr
                  << " dB, p99.9 " << fd.p999 * 255.0 << "/255, " << fd.pixels << " px\n";
        if (fd.within.psnr < kMinFurPsnrDb || fd.p999 > kMaxFurP999) {
            save(gpu, "ref-" + presetId + "-" + shape + "-" + v.name + "-gpu");
            save(cpu, "ref-" + presetId + "-" + shape + "-" + v.name + "-cpu");
            save(fur::differenceImage(gpu, cpu, 8.0),
                 "ref-" + presetId + "-" + shape + "-" + v.name + "-diff");
        }
        EXPECT_GE(fd.within.psnr, kMinFurPsnrDb);
        EXPECT_LE(fd.p999, kMaxFurP999);
        EXPECT_GT(fd.pixels, 1000u) << "the frame shows fur";
    }
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, ReferenceMatch,
                         ::testing::Combine(furtest::kBuiltinPresetIds, ::testing::Values("box", "sphere")),
                         [](const auto& paramInfo) {
                             return furtest::testNamePart(std::get<0>(paramInfo.param)) + "_" +
                                    std::get<1>(paramInfo.param);
                         });

TEST_F(GlTest, StrongWindSwaysAsTheReferenceSways)
{
    // At the demo's amplitude a sway constant off by 3 % (0.3626 for 0.3726)
    // still gave 43.5 dB: the sway moves the tips by half a unit at most.
    // Ten times the amplitude, and every shell swaying fully (stiffness 0),
    // makes the wind's constants, phase and gust decide most of the image.
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.wind.waveScale = 5.0;
    preset.wind.stiffness = 0.0;
    const fur::Mesh mesh = fur::makeRoundedBox();
    load(preset, mesh);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    for (const double t : {0.4, 3.3}) {
        fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
        f.timeSeconds = t;
        const fur::Image gpu = render(f, 256, 256);
        const fur::Image cpu = fur::renderReference(preset, mesh, textures, f, 256, 256);
        const fur::ImageDifference d = fur::compareImages(gpu, cpu);
        std::cout << "[ psnr     ] strong wind at " << t << " s: " << d.psnr << " dB\n";
        const float background[3] = {float(f.background.r), float(f.background.g), float(f.background.b)};
        const fur::FurPixelDifference fd = fur::compareFurPixels(gpu, cpu, background);
        std::cout << "[ fur-psnr ] strong wind at " << t << ": " << fd.within.psnr << " dB, p99.9 "
                  << fd.p999 * 255.0 << "/255, " << fd.pixels << " px\n";
        EXPECT_GE(fd.within.psnr, kMinFurPsnrDb) << t;
        EXPECT_LE(fd.p999, kMaxFurP999) << t;
    }
}

class Convergence : public GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(Convergence, CorrectedErrorFallsAsTheShellCountGrows)
{
    // The model converges: M corrected shells approach 256 as M grows, below
    // the authored count grouped (each drawn shell composites its authored
    // ones), above it with the power. Both are blended in half float: an
    // 8-bit target rounds each faint shell's contribution to 1/255, a bias
    // that grows with M (measured: in RGBA8 the error is least near 16-64
    // shells, then rises again; see docs/benchmarks.md). Tolerance: 0.3 dB
    // between neighbours.
    const fur::Preset preset = *fur::findBuiltinPreset(GetParam());
    load(preset);
    fur::FrameParams f;
    f.camera = fur::demoCamera();
    f.model = fur::turntable(0.5);
    f.timeSeconds = 0.3;
    f.shellCount = 256;
    const fur::Image reference = render(f, 320, 180, nullptr, fur::ColourFormat::Rgba16F);
    double previous = 0.0, first = 0.0;
    for (int m : {2, 4, 8, 16, 32, 64, 128}) {
        f.shellCount = m;
        const double psnr =
            fur::compareImages(render(f, 320, 180, nullptr, fur::ColourFormat::Rgba16F), reference).psnr;
        std::cout << "[ converge ] " << GetParam() << " " << m << " shells: " << psnr << " dB\n";
        EXPECT_GT(psnr, previous - 0.3) << m << " shells";
        if (m == 2)
            first = psnr;
        previous = std::max(previous, psnr);
    }
    EXPECT_GT(previous, first + 6.0) << "many shells are much closer to the limit than 2";
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, Convergence, furtest::kBuiltinPresetIds, furtest::PresetIdName());

// Fewer shells than half the authored count composite their groups of
// authored shells (fur/shell_groups.hpp): the reference renderer follows
// the same texture walk with analytic UV derivatives where the GPU takes
// its 2x2 differences, inside the same threshold.
class GroupedReferenceMatch : public GlTest,
                              public ::testing::WithParamInterface<std::tuple<std::string, int>> {};

TEST_P(GroupedReferenceMatch, GroupedShellsEqualTheCpuReference)
{
    const auto& [presetId, shells] = GetParam();
    const fur::Preset preset = *fur::findBuiltinPreset(presetId);
    const fur::Mesh mesh = fur::makeRoundedBox();
    load(preset, mesh);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    for (const fur::ReferenceView& v : fur::kReferenceViews) {
        SCOPED_TRACE(v.name);
        const fur::FrameParams f = fur::referenceViewFrame(v, shells);
        fur::FrameStats stats;
        const fur::Image gpu = render(f, 256, 256, &stats);
        EXPECT_NE(stats.variant.find("+groups"), std::string::npos) << stats.variant;
        const fur::Image cpu = fur::renderReference(preset, mesh, textures, f, 256, 256);
        const double psnr = fur::compareImages(gpu, cpu).psnr;
        std::cout << "[ psnr     ] " << presetId << " " << shells << " grouped shells " << v.name << ": "
                  << psnr << " dB\n";
        const float background[3] = {float(f.background.r), float(f.background.g), float(f.background.b)};
        const fur::FurPixelDifference fd = fur::compareFurPixels(gpu, cpu, background);
        std::cout << "[ fur-psnr ] " << presetId << " " << shells << " grouped shells " << v.name << ": "
                  << fd.within.psnr << " dB, p99.9 " << fd.p999 * 255.0 << "/255, " << fd.pixels << " px\n";
        EXPECT_GE(fd.within.psnr, kMinFurPsnrDb);
        EXPECT_LE(fd.p999, kGroupedMaxFurP999);
    }
}

INSTANTIATE_TEST_SUITE_P(FewShells, GroupedReferenceMatch,
                         ::testing::Values(std::make_tuple("leopard", 4), std::make_tuple("leopard", 7),
                                           std::make_tuple("moss", 3), std::make_tuple("chick", 1)),
                         [](const auto& paramInfo) {
                             return furtest::testNamePart(std::get<0>(paramInfo.param)) + "_" +
                                    std::to_string(std::get<1>(paramInfo.param));
                         });

TEST_F(GlTest, GroupedShellsKeepTheAuthoredLook)
{
    // Leopard, 5 shells for its 20, the demo's view from 4x its distance
    // (fur 3.2 px deep at 640x360). Grouped, the 5 read the texels the 20
    // would (one read per authored shell) and composite them as the 20
    // blend; what is left is the outline, where the outermost shell covers
    // pixels its inner shells do not reach, and the 8-bit rounding per
    // group instead of per shell. Measured on llvmpipe: 52.5 dB; the power
    // correction alone (the model before groups) gave 42.0 dB in this view.
    const fur::Preset preset = fur::defaultPreset();
    load(preset);
    fur::FrameParams f;
    f.camera = fur::demoCamera();
    f.camera.eye *= 4.0;
    fur::fitClipPlanes(f.camera, m_renderer->furBounds());
    f.model = fur::turntable(0.5);
    f.timeSeconds = 0.3;
    const fur::Image authored = render(f, 640, 360);
    f.shellCount = 5;
    const double psnr = fur::compareImages(render(f, 640, 360), authored).psnr;
    std::cout << "[ grouped  ] 5 grouped shells against the authored 20: " << psnr << " dB\n";
    EXPECT_GE(psnr, 48.0);
}

namespace {

// Stripes across v, `period` texels wide, as a 64 x 64 image: `on` and
// `off` alternate (every channel).
fur::Image stripes(int channels, int period, std::vector<float> on, std::vector<float> off)
{
    fur::Image image(64, 64, channels);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < channels; ++c)
                image.at(x, y, c) = ((y / period) % 2 == 0 ? on : off)[std::size_t(c)];
    return image;
}

} // namespace

TEST_F(GlTest, GroupedShellsFollowTheParallax)
{
    // A plane seen at about 50 degrees from its normal with fur 1.6 units
    // long (16 shells: about 7 texels of parallax from root to tip) over
    // diffuse and mask stripes across the view: each authored shell shows
    // the stripes shifted. 4 grouped shells have to read every authored
    // shell's texels where the view ray meets it. Measured on llvmpipe,
    // 192x192, 4 grouped shells against the 16 authored ones: 35.0 dB; with
    // the shift's sign flipped in fur.frag 16.6 dB, without the shift 21.4 dB.
    fur::Preset p = fur::defaultPreset();
    p.shells.layers = 16;
    p.shells.thickness = 0.1;
    p.wind.waveScale = 0.0;
    p.wind.strength = 0.0;
    p.ramp = fur::ColourRamp::twoStop({1.0, 1.0, 1.0, 0.6}, {1.0, 1.0, 1.0, 0.3});
    fur::MaterialTextures textures;
    textures.diffuse = stripes(4, 5, {1.0f, 0.2f, 0.1f, 1.0f}, {0.1f, 0.3f, 1.0f, 1.0f});
    textures.alpha = stripes(1, 3, {1.0f}, {0.0f});
    const fur::Mesh plane = fur::makePlane(10.0, 8);
    load(p, plane);
    m_renderer->setTextures(textures);
    fur::FrameParams f;
    f.camera.eye = {0.0, -22.0, 18.0};
    f.camera.target = {0.0, 0.0, 2.0};
    f.camera.up = {0.0, 0.0, 1.0};
    f.camera.fovYDegrees = 40.0;
    fur::fitClipPlanes(f.camera, m_renderer->furBounds());
    const fur::Image authored = render(f, 192, 192);
    f.shellCount = 4;
    fur::FrameStats stats;
    const fur::Image grouped = render(f, 192, 192, &stats);
    ASSERT_NE(stats.variant.find("+groups"), std::string::npos) << stats.variant;
    const double psnr = fur::compareImages(grouped, authored).psnr;
    std::cout << "[ grouped  ] parallax: 4 grouped shells against the authored 16: " << psnr << " dB\n";
    if (psnr < 30.0) {
        save(authored, "parallax-authored");
        save(grouped, "parallax-grouped");
        save(fur::differenceImage(grouped, authored, 4.0), "parallax-diff");
    }
    EXPECT_GE(psnr, 30.0);
    // The CPU reference walks the same texels.
    const double cpu =
        fur::compareImages(grouped, fur::renderReference(p, plane, textures, f, 192, 192)).psnr;
    std::cout << "[ grouped  ] parallax: GPU against the CPU reference: " << cpu << " dB\n";
    EXPECT_GE(cpu, fur::kReferenceMatchDb); // the whole frame: a plane filling it
}
