// Light through the fur (ShadingSettings::selfShadow, FUR_SELF_SHADOW;
// docs/shading.md, "Light through the fur"): on an opaque plane the
// transmittance worked out by hand, the GPU's estimate (the mask's line
// means, coverage_lines.hpp) against the CPU reference's fine trace through
// the shells' own coverage (sphere, torus, grouped shells, a grazing light,
// a skinned tube under its clip), and nothing of it where it is off.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/colour_space.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/renderer_diagnostics.hpp>

#include <cmath>
#include <iostream>

using furtest::GlTest;

namespace {

bool hasFeature(const fur::FrameStats& stats, const char* feature)
{
    return stats.variant.find(feature) != std::string::npos;
}

fur::Preset selfShadowed(const char* builtin, double strength = 1.0, double density = 4.0)
{
    fur::Preset p = *fur::findBuiltinPreset(builtin);
    p.shading.selfShadow = strength;
    p.shading.selfShadowDensity = density;
    return p;
}

// One world light at `elevation` degrees above the XY plane (the test
// plane's: n.l = sin(elevation)), no ambient.
// The frame with none of its lights casting: self-shadowing alone (the
// fur's and the body's cast shadows are shadow_map_test.cpp's).
fur::FrameParams alone(fur::FrameParams f)
{
    for (fur::DirectionalLight& light : f.stage.lights)
        light.shadows = false;
    return f;
}

fur::Stage oneLight(double elevationDegrees, double intensity)
{
    fur::Stage s;
    s.lights = {{30.0, elevationDegrees, {1.0, 1.0, 1.0}, intensity, fur::LightSpace::World}};
    s.ambient.kind = fur::AmbientKind::None;
    return s;
}

class SelfShadow : public GlTest {
protected:
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(SelfShadow, OnAnOpaquePlaneTheOuterShellShowsTheTransmittanceWorkedOutByHand)
{
    // Mask, diffuse and ramp all white and opaque: only the outermost of
    // the 8 shells shows, at h = 7/8, its path climbing 1/8 of the fur
    // through coverage 1. Wrapped Lambert alone (normalBlend 1, wrap 0), no
    // occlusion, lobes or rim: its colour is intensity x max(n.l, 0) x S,
    // S = 1 - s (1 - exp(-density x 1/8 / max(n.l, 0.2))), in linear light
    // (white decodes to 1), shown encoded.
    fur::Preset p = furtest::matteLitMoss();
    const fur::Mesh plane = fur::makePlane();
    fur::FrameParams f = furtest::orbitFramed(p, plane.bounds(), glm::dvec3(0, 0, 1), 1.0, 0.3, 1.2);
    f.shellCount = 8;
    struct Case {
        double elevation, intensity, strength, density;
    };
    // n.l = 0.5: exp(-1) and half of it; n.l = 0.1 crosses as at 0.2: exp(-2.5).
    const Case cases[] = {
        {30.0, 1.6, 1.0, 4.0}, {30.0, 1.6, 0.5, 4.0}, {std::asin(0.1) * 180.0 / M_PI, 8.0, 1.0, 4.0}};
    for (const Case& c : cases) {
        p.shading.selfShadow = c.strength;
        p.shading.selfShadowDensity = c.density;
        f.stage = oneLight(c.elevation, c.intensity);
        load(p, plane);
        fur::FrameStats stats;
        const fur::Image got = render(f, 64, 64, &stats);
        EXPECT_TRUE(hasFeature(stats, "+self-shadow")) << stats.variant;
        const double nl = std::sin(c.elevation * M_PI / 180.0);
        const double transmittance = std::exp(-c.density * 0.125 / std::max(nl, 0.2));
        const double expected =
            fur::linearToSrgb(c.intensity * nl * (1.0 - c.strength * (1.0 - transmittance)));
        const double centre = got.at(32, 32, 0);
        std::cout << "[ measure  ] opaque plane, n.l " << nl << ", strength " << c.strength << ": "
                  << centre * 255.0 << "/255, by hand " << expected * 255.0 << "/255\n";
        EXPECT_NEAR(centre, expected, 1.5 / 255.0);
    }
}

TEST_F(SelfShadow, OffItCompilesNothingAndChangesNoPixel)
{
    // Strength 0 is the lit frame as before: no variant, whatever the density
    // (under lights that cast no shadow: the density is the fur's cast
    // shadow's too, which darkens by design, docs/shading.md).
    const fur::Mesh sphere = fur::makeUvSphere();
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    for (fur::DirectionalLight& light : f.stage.lights)
        light.shadows = false;
    load(*fur::findBuiltinPreset("silky-fur"), sphere);
    fur::FrameStats stats;
    const fur::Image plain = render(f, 128, 128, &stats);
    EXPECT_FALSE(hasFeature(stats, "self-shadow")) << stats.variant;
    load(selfShadowed("silky-fur", 0.0, 20.0), sphere);
    EXPECT_EQ(furtest::maxAbsDifference(plain, render(f, 128, 128, &stats)), 0.0);
    EXPECT_FALSE(hasFeature(stats, "self-shadow")) << stats.variant;
    // On, the coat is darker, and more so the denser it is.
    load(selfShadowed("silky-fur", 1.0, 2.0), sphere);
    const double light = furtest::meanChannel(render(f, 128, 128), 1);
    load(selfShadowed("silky-fur", 1.0, 8.0), sphere);
    const double dense = furtest::meanChannel(render(f, 128, 128), 1);
    EXPECT_LT(light, furtest::meanChannel(plain, 1));
    EXPECT_LT(dense, light);
}

TEST_F(SelfShadow, TheGpuEstimateMatchesTheReferenceTrace)
{
    // The reference integrates the coverage along each path in 64 steps,
    // through its own shells' alpha and the triangle's exact UV per world
    // step; the GPU reads the mask's line means twice a light, the UV step
    // from screen derivatives. Full strength, density 3.
    const fur::Mesh sphere = fur::makeUvSphere();
    const fur::Preset silky = selfShadowed("silky-fur", 1.0, 3.0);
    fur::FrameStats stats;
    load(silky, sphere);
    EXPECT_TRUE(furMatchesReference(silky, sphere, fur::loadMaterialTextures(silky.textures, ""),
                                    alone(fur::referenceViewFrame(fur::kReferenceViews[0])),
                                    "self-shadow-sphere", &stats));
    EXPECT_TRUE(hasFeature(stats, "+self-shadow")) << stats.variant;
    // A light low over the surface: long paths to the side.
    fur::FrameParams grazing = alone(fur::referenceViewFrame(fur::kReferenceViews[1]));
    grazing.stage.lights = {{60.0, 8.0, {1.0, 0.95, 0.9}, 2.0, fur::LightSpace::Camera}};
    EXPECT_TRUE(furMatchesReference(silky, sphere, fur::loadMaterialTextures(silky.textures, ""), grazing,
                                    "self-shadow-grazing"));
    // Fewer shells than authored (Velvet Plush, 4 for 10): each group
    // shadowed where it is lit, at its outermost shell.
    const fur::Preset velvet = selfShadowed("velvet-plush", 1.0, 3.0);
    load(velvet, sphere);
    EXPECT_TRUE(furMatchesReference(velvet, sphere, fur::loadMaterialTextures(velvet.textures, ""),
                                    alone(fur::referenceViewFrame(fur::kReferenceViews[2], 4)),
                                    "self-shadow-groups", &stats));
    EXPECT_TRUE(hasFeature(stats, "+groups")) << stats.variant;
    // Moss's broad clumps on a torus, strength 0.8.
    const fur::Mesh torus = *fur::makeBuiltinShape("torus");
    const fur::Preset moss = selfShadowed("lit-moss", 0.8, 6.0);
    load(moss, torus);
    EXPECT_TRUE(furMatchesReference(moss, torus, fur::loadMaterialTextures(moss.textures, ""),
                                    alone(fur::referenceViewFrame(fur::kReferenceViews[1])),
                                    "self-shadow-torus"));
}

TEST_F(SelfShadow, ASkinnedTubeUnderItsClipMatchesTheReference)
{
    EXPECT_TRUE(bendingTubeMatchesReference(
        selfShadowed("silky-fur", 0.8, 3.0),
        fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf"))), "self-shadow-skinned"));
}

TEST_F(SelfShadow, TheLineMeansAreMadeOnceAMaskAndOnlyWhenShadowed)
{
    // Lit without it, never made; on, made on the first frame and kept
    // through other frames and other shading; a new mask makes them again.
    const fur::Mesh sphere = fur::makeUvSphere();
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    load(*fur::findBuiltinPreset("silky-fur"), sphere);
    render(f, 64, 64);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).coverageLines, 0);
    fur::Preset p = selfShadowed("silky-fur");
    m_renderer->setPreset(p);
    render(f, 64, 64);
    render(fur::referenceViewFrame(fur::kReferenceViews[1]), 64, 64);
    p.shading.selfShadowDensity = 7.0;
    m_renderer->setPreset(p);
    render(f, 64, 64);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).coverageLines, 1);
    p.textures.alpha.generator.seed += 1;
    m_renderer->setPreset(p);
    m_renderer->setTextures(fur::loadMaterialTextures(p.textures, ""));
    render(f, 64, 64);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).coverageLines, 2);
}

namespace {

// The mean of the green channel over the pixels where either image is not
// the background (by more than 3/255).
std::pair<double, double> furMeans(const fur::Image& a, const fur::Image& b, const glm::dvec4& background)
{
    double sa = 0.0, sb = 0.0;
    long long n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const auto off = [&](const fur::Image& i) {
                for (int c = 0; c < 3; ++c)
                    if (std::abs(i.at(x, y, c) - background[c]) > 3.0 / 255.0)
                        return true;
                return false;
            };
            if (off(a) || off(b)) {
                sa += a.at(x, y, 1);
                sb += b.at(x, y, 1);
                ++n;
            }
        }
    return {sa / double(std::max(n, 1LL)), sb / double(std::max(n, 1LL))};
}

} // namespace

TEST_F(SelfShadow, ShapedStrandsDarkenAsMuchAsTheTraceOnTheWhole)
{
    // Curly Wool (taper, length variation, curl, clumps): the line means
    // hold each texel's shaped coverage over the fur's height (the clump's
    // squeeze included), and the climb is weighted by how that coverage
    // falls with height; where the curls and clumps put each strand is not
    // in them, so pixel by pixel the frame is far from the trace (about
    // 22 dB), but its fur as a whole is as dark: within 3 % of the trace's
    // mean. (Without the height weighting 3.5-5.6 % darker; with the mask's
    // profile alone 18-21 %.)
    const fur::Preset wool = selfShadowed("curly-wool", 1.0, 3.0);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(wool.textures, "");
    const std::pair<fur::Mesh, const fur::ReferenceView*> cases[] = {
        {*fur::makeBuiltinShape("torus"), &fur::kReferenceViews[0]},
        {fur::makeUvSphere(), &fur::kReferenceViews[1]}};
    for (const auto& [mesh, view] : cases) {
        load(wool, mesh);
        const fur::FrameParams f = fur::referenceViewFrame(*view);
        fur::FrameStats stats;
        // 128 x 128: a mean needs no more, and the trace of shaped strands is slow.
        const fur::Image gpu = render(f, 128, 128, &stats);
        EXPECT_TRUE(hasFeature(stats, "+strand-shape") && hasFeature(stats, "+self-shadow")) << stats.variant;
        const fur::Image cpu = fur::renderReference(wool, mesh, textures, f, 128, 128);
        const auto [gpuMean, cpuMean] = furMeans(gpu, cpu, f.background);
        std::cout << "[ measure  ] Curly Wool self-shadowed, " << view->name << ": mean " << gpuMean * 255.0
                  << "/255 against the trace's " << cpuMean * 255.0 << "/255\n";
        EXPECT_NEAR(gpuMean / cpuMean, 1.0, 0.03) << view->name;
    }
}
