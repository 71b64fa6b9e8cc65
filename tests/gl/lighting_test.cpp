// Lit fur on the GPU against the CPU reference (docs/shading.md), and what
// the stage must not touch: unlit presets.

#include <furtest/gl_fixture.hpp>

#include <fur/image/colour_space.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/lighting/stage.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <algorithm>
#include <iostream>

using furtest::GlTest;

namespace {

// A second stage unlike the default: two world-fixed coloured lights, one
// low behind the model (the rim), and a tinted hemisphere.
fur::Stage secondStage()
{
    fur::Stage s;
    s.lights = {{35.0, 20.0, {1.0, 0.8, 0.6}, 1.4, fur::LightSpace::World},
                {200.0, 5.0, {0.5, 0.7, 1.0}, 1.0, fur::LightSpace::World}};
    s.ambient.kind = fur::AmbientKind::Hemisphere;
    s.ambient.sky = {0.1, 0.15, 0.3};
    s.ambient.ground = {0.25, 0.15, 0.05};
    return s;
}

} // namespace

class LitReferenceMatch : public GlTest,
                          public ::testing::WithParamInterface<std::tuple<std::string, std::string>> {};

TEST_P(LitReferenceMatch, GpuEqualsTheCpuReferenceUnderTwoStages)
{
    const auto& [presetId, shape] = GetParam();
    const fur::Preset preset = *fur::findBuiltinPreset(presetId);
    ASSERT_TRUE(preset.shading.lit());
    const fur::Mesh mesh = *fur::makeBuiltinShape(shape);
    load(preset, mesh);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    const std::pair<const char*, fur::Stage> stages[] = {{"default", fur::defaultStage()},
                                                         {"second", secondStage()}};
    for (const auto& [stageName, stage] : stages) {
        for (const fur::ReferenceView& v : fur::kReferenceViews) {
            SCOPED_TRACE(std::string(stageName) + " " + v.name);
            fur::FrameParams f = fur::referenceViewFrame(v);
            f.stage = stage;
            fur::FrameStats stats;
            const fur::Image gpu = render(f, 256, 256, &stats);
            EXPECT_NE(stats.variant.find("+lit"), std::string::npos) << stats.variant;
            const fur::Image cpu = fur::renderReference(preset, mesh, textures, f, 256, 256);
            const fur::ImageDifference d = fur::compareImages(gpu, cpu);
            std::cout << "[ psnr     ] " << presetId << " " << shape << " " << stageName << " " << v.name
                      << ": " << d.psnr << " dB\n";
            if (d.psnr < fur::kReferenceMatchDb) {
                const std::string name = "lit-" + presetId + "-" + shape + "-" + stageName + "-" + v.name;
                save(gpu, name + "-gpu");
                save(cpu, name + "-cpu");
                save(fur::differenceImage(gpu, cpu, 8.0), name + "-diff");
            }
            EXPECT_GE(d.psnr, fur::kReferenceMatchDb);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(LitBuiltins, LitReferenceMatch,
                         ::testing::Combine(furtest::kLitPresetIds, ::testing::Values("box", "sphere")),
                         [](const auto& paramInfo) {
                             return furtest::testNamePart(std::get<0>(paramInfo.param)) + "_" +
                                    std::get<1>(paramInfo.param);
                         });

namespace {

// Leopard lit with every term switched on, so that each one decides part of
// the image: strong lobes, rim and occlusion.
fur::Preset litLeopard()
{
    fur::Preset p = *fur::findBuiltinPreset("leopard");
    p.shading = fur::findBuiltinPreset("silky-fur")->shading;
    p.shading.rimStrength = 1.0;
    p.shading.primary.strength = 1.0;
    p.shading.secondary.strength = 0.8;
    return p;
}

} // namespace

class LitFeatures : public GlTest {
protected:
    // GPU against reference for `preset` on `mesh` in frame `f`.
    double compare(const fur::Preset& preset, const fur::Mesh& mesh, const fur::FrameParams& f,
                   const std::string& name)
    {
        load(preset, mesh);
        const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
        const fur::Image gpu = render(f, 256, 256);
        const fur::Image cpu = fur::renderReference(preset, mesh, textures, f, 256, 256);
        const double psnr = fur::compareImages(gpu, cpu).psnr;
        std::cout << "[ psnr     ] " << name << ": " << psnr << " dB\n";
        if (psnr < fur::kReferenceMatchDb) {
            save(gpu, "lit-" + name + "-gpu");
            save(cpu, "lit-" + name + "-cpu");
        }
        return psnr;
    }
};

TEST_F(LitFeatures, NoiseMaskStrongWindAndFewerShellsMatchTheReference)
{
    const fur::Mesh sphere = fur::makeUvSphere();
    fur::Preset p = litLeopard();
    p.shading.secondaryMask = fur::SpecularMask::Noise;
    p.shading.maskScale = 6.0;
    EXPECT_GE(compare(p, sphere, fur::referenceViewFrame(fur::kReferenceViews[1]), "noise-mask"),
              fur::kReferenceMatchDb);

    // Ten times the sway and every shell swaying fully: the strand tangent
    // leans with the wind, and the highlights with it.
    fur::Preset windy = litLeopard();
    windy.wind.waveScale = 5.0;
    windy.wind.stiffness = 0.0;
    EXPECT_GE(compare(windy, sphere, fur::referenceViewFrame(fur::kReferenceViews[2]), "strong-wind"),
              fur::kReferenceMatchDb);
    windy.wind.stiffness = 0.5; // k < 1: the tangent's root case
    EXPECT_GE(compare(windy, sphere, fur::referenceViewFrame(fur::kReferenceViews[2]), "soft-stiffness"),
              fur::kReferenceMatchDb);

    // Fewer shells than authored: groups lit once at their outermost shell,
    // occluded per authored shell.
    EXPECT_GE(compare(litLeopard(), sphere, fur::referenceViewFrame(fur::kReferenceViews[0], 5), "groups"),
              fur::kReferenceMatchDb);
    // More shells than authored: the opacity correction under light.
    EXPECT_GE(
        compare(litLeopard(), sphere, fur::referenceViewFrame(fur::kReferenceViews[0], 40), "corrected"),
        fur::kReferenceMatchDb);
}

TEST_F(LitFeatures, AMirroredTurnedModelIsLitAsTheReferenceLightsIt)
{
    // The normal matrix and the world-fixed lights under a model matrix that
    // mirrors, scales unevenly and turns.
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    f.model =
        fur::turntable(0.7) * glm::dmat4(glm::dvec4(-1.0, 0.0, 0.0, 0.0), glm::dvec4(0.0, 1.3, 0.0, 0.0),
                                         glm::dvec4(0.0, 0.0, 0.8, 0.0), glm::dvec4(0.0, 0.0, 0.0, 1.0));
    f.stage = secondStage();
    EXPECT_GE(compare(litLeopard(), fur::makeUvSphere(), f, "mirrored"), fur::kReferenceMatchDb);
}

TEST_F(LitFeatures, AnEnvironmentsNineCoefficientsLightAsInTheReference)
{
    // Radiance with every SH band-1 and band-2 term in it, each channel a
    // different mix, and no lights: the ambient decides the image. The GPU
    // evaluates the basis in GLSL, the reference in C++
    // (IrradianceSH::evaluate): a coefficient in the wrong slot shows.
    fur::Image env(128, 64, 3);
    for (int y = 0; y < env.height; ++y)
        for (int x = 0; x < env.width; ++x) {
            const glm::dvec3 d = fur::equirectangularDirection((x + 0.5) / env.width, (y + 0.5) / env.height);
            const glm::dvec3 rgb(1.0 + 0.6 * d.x + 3.0 * d.x * d.y, 1.0 + 0.6 * d.y + 3.0 * d.y * d.z,
                                 1.0 + 0.6 * d.z + 3.0 * d.x * d.z + 2.0 * (d.x * d.x - d.y * d.y) +
                                     1.0 * (3.0 * d.z * d.z - 1.0));
            for (int c = 0; c < 3; ++c)
                env.at(x, y, c) = float(std::max(rgb[c], 0.0) * 0.5);
        }
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    f.stage = fur::Stage{};
    f.stage.ambient.kind = fur::AmbientKind::Environment;
    f.stage.ambient.environment = fur::irradianceFromEquirectangular(env);
    f.stage.ambient.environmentLinear = f.stage.ambient.environment; // radiance, linear already
    f.stage.ambient.intensity = 1.5;
    fur::Preset p = litLeopard();
    p.shading.occlusion = 0.2;
    EXPECT_GE(compare(p, fur::makeUvSphere(), f, "environment"), fur::kReferenceMatchDb);
    f.model = fur::turntable(2.0);
    EXPECT_GE(compare(p, fur::makeUvSphere(), f, "environment-turned"), fur::kReferenceMatchDb);
}

TEST_F(GlTest, AnUnlitPresetIgnoresTheStageAndCompilesNoLighting)
{
    // The five demo presets keep the demo's image: the stage must not reach
    // them, and their shader has no lighting code (no "+lit" variant).
    const fur::Preset leopard = *fur::findBuiltinPreset("leopard");
    load(leopard, fur::makeUvSphere());
    fur::FrameParams a = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::FrameParams b = a;
    b.stage = secondStage();
    fur::FrameParams none = a;
    none.stage = fur::Stage{};
    fur::FrameStats stats;
    const fur::Image imageA = render(a, 200, 200, &stats);
    EXPECT_EQ(stats.variant.find("lit"), std::string::npos) << stats.variant;
    EXPECT_EQ(furtest::maxAbsDifference(imageA, render(b, 200, 200)), 0.0);
    EXPECT_EQ(furtest::maxAbsDifference(imageA, render(none, 200, 200)), 0.0);
}

TEST_F(GlTest, LightingChangesWithTheStageAndTheLightDirection)
{
    // Lit Moss reads as a surface (normalBlend 1: wrapped Lambert of N):
    // under a light from the camera it is brighter than under the same
    // light from behind the model, and black with no light. (Pure
    // Kajiya-Kay fur would not be: sin(T, L) is 0 for strands pointing at
    // the light, 1 for strands across it on either side of the body.)
    const fur::Preset moss = *fur::findBuiltinPreset("lit-moss");
    load(moss, fur::makeUvSphere());
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    f.background = {0.0, 0.0, 0.0, 1.0};
    f.stage = fur::Stage{};
    f.stage.lights = {{0.0, 0.0, {1.0, 1.0, 1.0}, 1.0, fur::LightSpace::Camera}};
    const fur::Image front = render(f, 128, 128);
    f.stage.lights[0].azimuthDegrees = 180.0;
    const fur::Image behind = render(f, 128, 128);
    f.stage.lights.clear();
    const fur::Image dark = render(f, 128, 128);
    const double lumFront = furtest::meanChannel(front, 0) + furtest::meanChannel(front, 1);
    const double lumBehind = furtest::meanChannel(behind, 0) + furtest::meanChannel(behind, 1);
    EXPECT_GT(lumFront, 2.0 * lumBehind);
    EXPECT_LT(furtest::meanChannel(dark, 0), 1.0 / 255.0); // no light, no ambient: black fur on black
}

TEST_F(GlTest, LitTermsSwitchedOffCompileAway)
{
    // A feature is a variant: Lit Moss has no lobes and no rim, so its
    // shells compile neither; Silky Fur has both; no lights, no light loop.
    fur::FrameStats stats;
    load(*fur::findBuiltinPreset("lit-moss"), fur::makeUvSphere());
    render(fur::referenceViewFrame(fur::kReferenceViews[0]), 64, 64, &stats);
    EXPECT_NE(stats.variant.find("+lit3"), std::string::npos) << stats.variant;
    EXPECT_EQ(stats.variant.find("+lobes"), std::string::npos) << stats.variant;
    EXPECT_EQ(stats.variant.find("+rim"), std::string::npos) << stats.variant;
    load(*fur::findBuiltinPreset("silky-fur"), fur::makeUvSphere());
    render(fur::referenceViewFrame(fur::kReferenceViews[0]), 64, 64, &stats);
    EXPECT_NE(stats.variant.find("+lit3+lobes+rim+strand-mask"), std::string::npos) << stats.variant;
    fur::FrameParams dark = fur::referenceViewFrame(fur::kReferenceViews[0]);
    dark.stage.lights.clear();
    render(dark, 64, 64, &stats);
    EXPECT_NE(stats.variant.find("+lit0"), std::string::npos) << stats.variant;
    EXPECT_EQ(stats.variant.find("+lobes"), std::string::npos) << stats.variant;
}

TEST_F(LitFeatures, OneRendererFollowsEveryChangeOfVariant)
{
    // One renderer through stages of 1, 4, 0 and 3 lights and shading with
    // and without lobes and rim, in an order where a program kept from a
    // previous frame would draw the wrong terms: every frame as the
    // reference draws it.
    const fur::Mesh sphere = fur::makeUvSphere();
    fur::Preset lit = litLeopard();
    load(lit, sphere);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(lit.textures, "");
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    const auto check = [&](const fur::Preset& p, const std::string& name) {
        m_renderer->setPreset(p);
        const fur::Image gpu = render(f, 128, 128);
        const double psnr =
            fur::compareImages(gpu, fur::renderReference(p, sphere, textures, f, 128, 128)).psnr;
        std::cout << "[ psnr     ] " << name << ": " << psnr << " dB\n";
        EXPECT_GE(psnr, fur::kReferenceMatchDb) << name;
    };
    const fur::Stage standard = fur::defaultStage();
    f.stage = standard;
    f.stage.lights.resize(1);
    check(lit, "1 light");
    f.stage.lights = standard.lights;
    f.stage.lights.push_back({90.0, -30.0, {0.3, 1.0, 0.3}, 1.0, fur::LightSpace::World});
    check(lit, "4 lights");
    f.stage.lights.clear();
    check(lit, "no light");
    f.stage = standard;
    check(lit, "3 lights");
    fur::Preset flat = lit;
    flat.shading.primary.strength = flat.shading.secondary.strength = 0.0;
    flat.shading.rimStrength = 0.0;
    check(flat, "no lobes, no rim");
    check(lit, "lobes and rim again");
}

TEST_F(LitFeatures, ExposureAndTheFilmicCurveGradeTheLitFrameAsTheReferenceDoes)
{
    // A bright stage: the key light at 3, so the plain frame clips.
    const fur::Preset silky = *fur::findBuiltinPreset("silky-fur");
    const fur::Mesh sphere = fur::makeUvSphere();
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    f.stage.lights[0].intensity = 3.0;
    fur::FrameParams filmic = f;
    filmic.stage.exposure = 0.5;
    filmic.stage.toneMapping = fur::ToneMapping::Filmic;
    EXPECT_GE(compare(silky, sphere, filmic, "graded-filmic"), fur::kReferenceMatchDb);
    fur::FrameParams darker = f;
    darker.stage.exposure = -1.5;
    EXPECT_GE(compare(silky, sphere, darker, "graded-darker"), fur::kReferenceMatchDb);

    // By definition, on the GPU alone, among graded frames (blended alike,
    // above 1 kept): where the fur covers the body (no background shows
    // through: the same value over a white background) a stop down halves
    // every value the brighter frame holds unclipped, and the filmic curve
    // maps those values v to f(v) (dithering: within 2.5/255); the
    // background comes out as it was. The values are linear light's: each
    // pixel decoded from sRGB, worked on, encoded again.
    load(silky, sphere);
    fur::FrameStats stats;
    const fur::Image plain = render(f, 200, 200, &stats);
    EXPECT_EQ(stats.variant.find("graded"), std::string::npos) << stats.variant; // ungraded: no variant
    EXPECT_TRUE(stats.floatBlended); // linear light blends in the float target, graded or not
    EXPECT_GT(
        std::count_if(plain.pixels.begin(), plain.pixels.end(), [](float v) { return v >= 254.0f / 255.0f; }),
        50); // the plain frame clips
    fur::FrameParams oneDown = f, twoDown = f, curve = f;
    oneDown.stage.exposure = -1.0;
    twoDown.stage.exposure = -2.0;
    curve.stage.exposure = -1.0;
    curve.stage.toneMapping = fur::ToneMapping::Filmic;
    const fur::Image a = render(oneDown, 200, 200, &stats);
    EXPECT_NE(stats.variant.find("graded"), std::string::npos) << stats.variant;
    EXPECT_TRUE(stats.floatBlended);
    const fur::Image b = render(twoDown, 200, 200), c = render(curve, 200, 200);
    fur::FrameParams overWhite = oneDown;
    overWhite.background = {1.0, 1.0, 1.0, 1.0};
    const fur::Image white = render(overWhite, 200, 200);
    double worstHalf = 0.0, worstCurve = 0.0, worstBackground = 0.0;
    int compared = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool background = true, covered = true;
            for (int k = 0; k < 3; ++k) {
                background = background && std::abs(a.at(x, y, k) - f.background[k]) < 1.5 / 255.0 &&
                             std::abs(white.at(x, y, k) - 1.0) < 1.5 / 255.0;
                covered = covered && std::abs(a.at(x, y, k) - white.at(x, y, k)) < 1.5 / 255.0;
            }
            for (int k = 0; k < 3; ++k) {
                const double v = a.at(x, y, k);
                if (background) {
                    worstBackground =
                        std::max({worstBackground, std::abs(b.at(x, y, k) - v), std::abs(c.at(x, y, k) - v)});
                    continue;
                }
                if (!covered || v >= 254.0 / 255.0)
                    continue; // the background shows through, or clipped: what lies above 1 is not here
                ++compared;
                const double linear = fur::srgbToLinear(v);
                worstHalf = std::max(worstHalf, std::abs(b.at(x, y, k) - fur::linearToSrgb(linear / 2.0)));
                worstCurve =
                    std::max(worstCurve, std::abs(c.at(x, y, k) - fur::linearToSrgb(fur::toneMapped(
                                                                      linear, fur::ToneMapping::Filmic))));
            }
        }
    std::cout << "[ graded   ] " << compared << " values compared; worst " << worstHalf * 255.0 << ", "
              << worstCurve * 255.0 << ", background " << worstBackground * 255.0 << " /255\n";
    EXPECT_GT(compared, 1000);
    EXPECT_LE(worstHalf, 2.5 / 255.0);
    EXPECT_LE(worstCurve, 2.5 / 255.0);
    EXPECT_LE(worstBackground, 1.0 / 255.0);
}

TEST_F(GlTest, AnUnlitPresetIgnoresTheExposureAndTheCurve)
{
    const fur::Preset leopard = *fur::findBuiltinPreset("leopard");
    load(leopard, fur::makeUvSphere());
    fur::FrameParams a = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::FrameParams b = a;
    b.stage.exposure = 2.0;
    b.stage.toneMapping = fur::ToneMapping::Filmic;
    fur::FrameStats stats;
    const fur::Image graded = render(b, 160, 160, &stats);
    EXPECT_FALSE(stats.floatBlended);
    EXPECT_EQ(furtest::maxAbsDifference(render(a, 160, 160), graded), 0.0);
}
