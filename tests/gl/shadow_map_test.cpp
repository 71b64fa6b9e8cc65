// The body's shadows (DirectionalLight::shadows, FUR_SHADOW_MAP;
// docs/shading.md, "Shadows cast by the body"): a plane under a grazing
// light does not shadow itself (no acne, whatever the angle), a tower's
// shadow on its bare ground lands where the light's ray says, worked out by
// hand, and the GPU's shadow maps against the CPU reference's ray trace
// through the posed mesh (a sphere's far side, a tower over its ground, a
// skinned tube); frames without a shadowed light, and unlit presets, pay
// nothing.

#include "render/passes/shadow_views.hpp"

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/colour_space.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/lighting/stage.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/render/renderer_diagnostics.hpp>
#include <fur/render/shell_plan.hpp>

#include <glm/glm.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>

using furtest::GlTest;

namespace {

bool hasFeature(const fur::FrameStats& stats, const char* feature)
{
    return stats.variant.find(feature) != std::string::npos;
}

// One world light (azimuth and elevation in the stage's frame), casting
// shadows or not, no ambient.
fur::Stage oneLight(double azimuth, double elevation, bool shadows, double intensity = 1.0)
{
    fur::Stage s;
    s.lights = {{azimuth, elevation, {1.0, 1.0, 1.0}, intensity, fur::LightSpace::World}};
    s.lights[0].shadows = shadows;
    s.ambient.kind = fur::AmbientKind::None;
    return s;
}

// The default stage: its key light casts.
fur::Stage keyShadowed()
{
    fur::Stage s = fur::defaultStage();
    EXPECT_TRUE(s.lights[0].shadows);
    return s;
}

// The default stage, no light casting.
fur::Stage noneCasting()
{
    fur::Stage s = fur::defaultStage();
    for (fur::DirectionalLight& light : s.lights)
        light.shadows = false;
    return s;
}

// A world point's pixel (x right, y down) in a width x height frame.
glm::ivec2 pixelOf(const fur::FrameParams& f, const glm::dvec3& world, int width, int height)
{
    const glm::dvec4 clip = f.camera.projection(double(width) / double(height)) * f.camera.view() * f.model *
                            glm::dvec4(world, 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {int(std::floor((ndc.x * 0.5 + 0.5) * width)), int(std::floor((0.5 - ndc.y * 0.5) * height))};
}

class ShadowMaps : public GlTest {
protected:
    // The GPU against the reference on fur pixels (those off the background
    // in either): at least kReferenceFurMatchDb, and at most 0.5 % of them
    // off by more than 12/255. The reference's shadow is hard, the maps'
    // filtered over 2 x 2 texels: a pixel whose centre lies that near an
    // edge is partly lit on the GPU and wholly lit or dark in the reference,
    // so an edge's pixels may stand out (p99.9 elsewhere).
    ::testing::AssertionResult shadowedMatchesReference(const fur::Preset& preset, const fur::Mesh& mesh,
                                                        const fur::FrameParams& frame,
                                                        const std::string& name,
                                                        fur::FrameStats* stats = nullptr, int size = 256)
    {
        const fur::Image gpu = render(frame, size, size, stats);
        const fur::Image cpu = fur::renderReference(
            preset, mesh, fur::loadMaterialTextures(preset.textures, ""), frame, size, size);
        const float background[3] = {float(frame.background.r), float(frame.background.g),
                                     float(frame.background.b)};
        const fur::FurPixelDifference fd = fur::compareFurPixels(gpu, cpu, background);
        std::size_t outliers = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                for (int c = 0; c < 3; ++c)
                    if (std::abs(gpu.at(x, y, c) - cpu.at(x, y, c)) > fur::kReferenceFurMatchP999 + 1e-6) {
                        ++outliers;
                        break;
                    }
        const double share = double(outliers) / double(std::max<std::size_t>(fd.pixels, 1));
        std::cout << "[ fur-psnr ] " << name << ": " << fd.within.psnr << " dB, p99.9 " << fd.p999 * 255.0
                  << "/255, " << share * 100.0 << " % over 12/255, " << fd.pixels << " px\n";
        const bool match = fd.within.psnr >= fur::kReferenceFurMatchDb && share <= 0.005 && fd.pixels > 500;
        if (!match || std::getenv("FUR_SAVE_TEST_IMAGES"))
            saveComparison(gpu, cpu, name);
        if (match)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure()
               << name << ": " << fd.within.psnr << " dB (at least " << fur::kReferenceFurMatchDb << "), "
               << share * 100.0 << " % of " << fd.pixels << " px over 12/255 (at most 0.5 %)";
    }

    // The tower (1 x 3 x 1, y up, its foot at y = -1.5) on its 4 x 4
    // ground, loaded with Silky Fur; the frame orbiting it with the ground
    // bare and one casting light from the stage's azimuth 90 (+X for a y-up
    // mesh) at 45 deg, no ambient.
    struct Tower {
        fur::ImportedMesh im;
        fur::Preset preset;
        fur::FrameParams frame;
    };
    Tower loadTower()
    {
        Tower t{fur::importGltf(furtest::writeTowerOnGround(m_dir.file("scene.gltf"))),
                *fur::findBuiltinPreset("silky-fur"),
                {}};
        load(t.preset, t.im.mesh);
        t.frame = furtest::orbitFramed(t.preset, t.im.mesh.bounds(), glm::dvec3(t.im.mesh.up),
                                       fur::FurScale{}.resolve(t.im.mesh), 0.0, 0.6);
        t.frame.bareParts = fur::bareParts(t.im.mesh, {}, {"Floor"});
        t.frame.stage = oneLight(90.0, 45.0, true, 1.0);
        return t;
    }

    furtest::TempDir m_dir;
};

} // namespace

TEST_F(ShadowMaps, APlaneUnderAGrazingLightDoesNotShadowItself)
{
    // A flat surface cannot hide itself from a light above it: with the
    // normal offset read, its shadowed frame is its unshadowed frame at
    // every elevation, grazing ones included (acne would stripe it). Its fur
    // made clear (density 0): the fur's own shadow along a grazing ray is
    // real, and is the next test's.
    const fur::Mesh plane = fur::makePlane();
    for (const char* id : {"silky-fur", "lit-moss"}) {
        fur::Preset p = *fur::findBuiltinPreset(id);
        p.shading.selfShadowDensity = 0.0;
        load(p, plane);
        fur::FrameParams f = furtest::orbitFramed(p, plane.bounds(), glm::dvec3(0, 0, 1), 1.0, 0.3, 0.5);
        // Azimuths put the plane's slope along the map's axes and its diagonals.
        for (const auto& [azimuth, elevation] : {std::pair{30.0, 1.0},
                                                 {30.0, 4.0},
                                                 {45.0, 15.0},
                                                 {0.0, 15.0},
                                                 {-45.0, 30.0},
                                                 {120.0, 60.0},
                                                 {30.0, 60.0}}) {
            f.stage = oneLight(azimuth, elevation, false, 3.0);
            const fur::Image plain = render(f, 160, 160);
            f.stage.lights[0].shadows = true;
            fur::FrameStats stats;
            const fur::Image shadowed = render(f, 160, 160, &stats);
            EXPECT_TRUE(hasFeature(stats, "+shadow-map")) << stats.variant;
            EXPECT_EQ(stats.shadowMapDraws, 1);
            const double difference = furtest::maxAbsDifference(plain, shadowed);
            std::cout << "[ measure  ] " << id << " plane, light at " << azimuth << ", " << elevation
                      << " deg: shadowed against unshadowed, largest difference " << difference * 255.0
                      << "/255\n";
            // (1/255 where the shadowed variant's sum of the lights, per fragment, rounds the other way.)
            EXPECT_LE(difference, 1.5 / 255.0) << id << " at " << azimuth << ", " << elevation << " deg";
        }
    }
}

TEST_F(ShadowMaps, UnderAGrazingLightAPlanesFurShadowsItsFurAsTheReferenceTraces)
{
    // Low over a furred plane the light's ray crosses the strands ahead of
    // each point for many fur lengths: the fur darkens itself, as the
    // reference's ray through every shell says.
    const fur::Mesh plane = fur::makePlane();
    for (const char* id : {"silky-fur", "lit-moss"}) {
        const fur::Preset p = *fur::findBuiltinPreset(id);
        load(p, plane);
        fur::FrameParams f = furtest::orbitFramed(p, plane.bounds(), glm::dvec3(0, 0, 1), 1.0, 0.3, 0.5);
        for (const double elevation : {8.0, 15.0}) {
            f.stage = oneLight(30.0, elevation, true, 3.0);
            fur::FrameStats stats;
            EXPECT_TRUE(shadowedMatchesReference(
                p, plane, f, std::string("fur-shadow-plane-") + id + "-" + std::to_string(int(elevation)),
                &stats, 160));
            EXPECT_EQ(stats.furShadowMapDraws, 1);
        }
        // Shadowed against the same fur made clear: darker at 4 degrees (the
        // map's texels across a plane seen so nearly edge on are too few to
        // match the trace there: docs/shading.md gives the figures).
        fur::Preset clear = p;
        clear.shading.selfShadowDensity = 0.0;
        f.stage = oneLight(30.0, 4.0, true, 3.0);
        const double shadowed = furtest::meanChannel(render(f, 128, 128), 1);
        load(clear, plane);
        const double unshadowed = furtest::meanChannel(render(f, 128, 128), 1);
        std::cout << "[ measure  ] " << id << " plane at 4 deg: mean green " << shadowed * 255.0
                  << " with the fur's shadow, " << unshadowed * 255.0 << " its fur clear /255\n";
        EXPECT_LT(shadowed, unshadowed - 0.25 / 255.0);
    }
}

TEST_F(ShadowMaps, TheFursShadowFallsOnTheGroundBesideTheBodysAndNowhereElse)
{
    // The tower's fur reaches past its body: where the light's ray to the
    // ground crosses it the ground is darker than with the same fur made
    // clear (density 0), a band round the body's shadow; far from the tower
    // the ground is the same to the pixel.
    Tower tower = loadTower();
    fur::FrameParams& f = tower.frame;
    f.stage = keyShadowed();
    f.stage.lights[0].space = fur::LightSpace::World;
    f.stage.lights[0].azimuthDegrees = 120.0;
    f.stage.lights[0].elevationDegrees = 40.0;
    const int size = 200;
    fur::FrameStats stats;
    const fur::Image shadowed = render(f, size, size, &stats);
    EXPECT_EQ(stats.furShadowMapDraws, 1);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).furShadowMaps, 1);
    fur::Preset clear = tower.preset;
    clear.shading.selfShadowDensity = 0.0;
    load(clear, tower.im.mesh);
    const fur::Image unshadowed = render(f, size, size);
    int darker = 0, lighter = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double d = shadowed.at(x, y, 1) - unshadowed.at(x, y, 1);
            darker += d < -2.0 / 255.0;
            lighter += d > 1.5 / 255.0;
        }
    const glm::ivec2 far = pixelOf(f, {-2.8, 2.8, 0.0}, size, size);
    std::cout << "[ measure  ] the fur's shadow: " << darker << " px darker by over 2/255, " << lighter
              << " lighter\n";
    EXPECT_GT(darker, size * size / 100);
    EXPECT_EQ(lighter, 0);
    EXPECT_NEAR(shadowed.at(far.x, far.y, 1), unshadowed.at(far.x, far.y, 1), 1e-6);
}

TEST_F(ShadowMaps, ATowersShadowFallsOnItsBareGroundWhereTheLightsRaySays)
{
    // The tower on its bare ground under one light (loadTower). A ground point at x = -1.5 sees the
    // light past the tower only if its ray, rising 1 in y for 1 in x, is
    // clear of it: from (-1.5, -1.5, 0) it meets the tower's side x = -0.5
    // at y = -0.5 (in shadow: black); from (-1.5, -1.5, 1.2) it passes in
    // front of the tower (lit: the floor's green 0.5 x cos 45, in linear
    // light: the floor's colour is its glTF factor, linear; shown encoded).
    Tower tower = loadTower();
    const fur::ImportedMesh& im = tower.im;
    const fur::Preset& p = tower.preset;
    fur::FrameParams& f = tower.frame;
    fur::FrameStats stats;
    const int size = 240;
    const fur::Image gpu = render(f, size, size, &stats);
    EXPECT_TRUE(hasFeature(stats, "+shadow-map")) << stats.variant;
    const glm::ivec2 shaded = pixelOf(f, {-1.5, -1.5, 0.0}, size, size);
    const glm::ivec2 lit = pixelOf(f, {-1.5, -1.5, 1.2}, size, size);
    const double litGreen = fur::linearToSrgb(0.5 * std::sqrt(0.5));
    std::cout << "[ measure  ] ground in the tower's shadow: " << gpu.at(shaded.x, shaded.y, 1) * 255.0
              << "/255 (by hand 0), beside it: " << gpu.at(lit.x, lit.y, 1) * 255.0 << "/255 (by hand "
              << litGreen * 255.0 << ")\n";
    EXPECT_NEAR(gpu.at(shaded.x, shaded.y, 1), 0.0, 1.0 / 255.0);
    EXPECT_NEAR(gpu.at(lit.x, lit.y, 1), litGreen, 1.5 / 255.0);
    // Without shadows the same ground point is lit.
    f.stage.lights[0].shadows = false;
    EXPECT_NEAR(render(f, size, size).at(shaded.x, shaded.y, 1), litGreen, 1.5 / 255.0);
    // And the whole frame, the tower's fur and its ground, as the reference traces it.
    f.stage = keyShadowed();
    f.stage.lights[0].space = fur::LightSpace::World;
    f.stage.lights[0].azimuthDegrees = 120.0;
    f.stage.lights[0].elevationDegrees = 40.0;
    EXPECT_TRUE(shadowedMatchesReference(p, im.mesh, f, "shadow-tower-ground"));
}

TEST_F(ShadowMaps, TheMapIsFittedToTheFurredPartsNotTheGroundTheyStandOn)
{
    // The tower's bare ground is far wider than the tower: the map spans the
    // tower and its fur (what can shadow them), its texel that fit's, the
    // same whether the ground is drawn bare or hidden, and finer than a fit
    // round the whole mesh.
    const Tower scene = loadTower();
    const fur::ImportedMesh& im = scene.im;
    const fur::Preset& p = scene.preset;
    const fur::FrameParams& f = scene.frame;
    const std::vector<std::uint32_t> floor = f.bareParts;
    render(f, 96, 96);
    const double bare = fur::diagnostics(*m_renderer).shadowMapTexel(0);
    const glm::dvec3 l = fur::lightDirection(f.stage.lights[0], f.camera.eye, f.camera.target, f.camera.up,
                                             fur::stageFrame(im.mesh.up));
    const double reach = fur::furReach(p, 1.0, f.furScale);
    const glm::dmat4 turn(glm::dmat3(f.model));
    const fur::Bounds whole = im.mesh.bounds().grown(reach).transformed(turn);
    const fur::Bounds tower = fur::furredBounds(im.mesh, floor).grown(reach).transformed(turn);
    const double towerTexel = fur::fitShadowView(tower, l, fur::kDefaultShadowMapSize, whole).texel;
    const double wholeTexel = fur::fitShadowView(whole, l, fur::kDefaultShadowMapSize).texel;
    std::cout << "[ measure  ] the map's texel " << bare << " (the tower's fit " << towerTexel
              << ", the whole mesh's " << wholeTexel << ")\n";
    EXPECT_NEAR(bare, towerTexel, 1e-9 * towerTexel);
    EXPECT_LT(bare, 0.75 * wholeTexel);
    fur::FrameParams hidden = f;
    hidden.bareParts.clear();
    hidden.hiddenParts = floor;
    render(hidden, 96, 96);
    EXPECT_NEAR(fur::diagnostics(*m_renderer).shadowMapTexel(0), towerTexel, 1e-9 * towerTexel);
}

TEST_F(ShadowMaps, TheSphereShadowsItsFarSideAsTheReferenceTraces)
{
    // The default stage's key light casting: the fur on the sphere's far
    // side from it (lit there by the strands' Kajiya-Kay term unshadowed)
    // darkens; the GPU's maps against the reference's rays on fur pixels.
    const fur::Mesh sphere = fur::makeUvSphere();
    for (const char* id : {"silky-fur", "velvet-plush"}) {
        const fur::Preset p = *fur::findBuiltinPreset(id);
        load(p, sphere);
        // The default stage's key light casts.
        fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
        f.stage = keyShadowed();
        // From the side and a little behind: much of the visible fur is beyond the terminator.
        f.stage.lights[0].azimuthDegrees = -110.0;
        f.stage.lights[0].elevationDegrees = 20.0;
        fur::FrameParams unshadowedSide = f;
        unshadowedSide.stage.lights[0].shadows = false;
        const double before = furtest::meanChannel(render(unshadowedSide, 128, 128), 1);
        fur::FrameStats stats;
        EXPECT_TRUE(shadowedMatchesReference(p, sphere, f, std::string("shadow-sphere-") + id, &stats));
        EXPECT_TRUE(hasFeature(stats, "+shadow-map")) << stats.variant;
        const double after = furtest::meanChannel(render(f, 128, 128), 1);
        std::cout << "[ measure  ] " << id << " sphere, mean green " << before * 255.0 << " unshadowed, "
                  << after * 255.0 << " shadowed /255\n";
        EXPECT_LT(after, before - 2.0 / 255.0);
    }
}

TEST_F(ShadowMaps, ASkinnedTubeUnderItsClipMatchesTheReference)
{
    // The palette poses the casters as it poses the fur: the map is of the
    // posed tube (FUR_SKIN in the caster too).
    furtest::TempDir dir;
    const fur::ImportedMesh tube = fur::importGltf(furtest::writeBendingCylinder(dir.file("tube.gltf")));
    // Framed and scaled as bendingTubeMatchesReference does, under a casting stage.
    fur::Preset scaled = *fur::findBuiltinPreset("silky-fur");
    scaled.shells.thickness *= 0.02;
    scaled.wind.waveScale *= 0.02;
    load(scaled, tube.mesh);
    for (const double time : {0.0, 0.7}) {
        const fur::Pose pose = tube.rig.pose(0, time);
        fur::FrameParams f = furtest::posedOrbitFramed(scaled, tube.mesh, pose, time, 0.7, 0.3);
        f.stage = keyShadowed();
        f.stage.lights[0].azimuthDegrees = 80.0;
        fur::FrameStats stats;
        EXPECT_TRUE(shadowedMatchesReference(scaled, tube.mesh, f,
                                             "shadow-skinned-" + std::to_string(int(time * 10)), &stats));
        EXPECT_TRUE(hasFeature(stats, "+skin") && hasFeature(stats, "+shadow-map")) << stats.variant;
    }
}

TEST_F(ShadowMaps, FramesWithoutAShadowedLightOrLitFurPayNothing)
{
    // No light casting: no variant, no map, no draw, the pixels as before
    // (the stage's map size alone changes nothing either). An unlit preset
    // under a casting stage: nothing of it at all.
    const fur::Mesh sphere = fur::makeUvSphere();
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    f.stage = noneCasting();
    load(*fur::findBuiltinPreset("silky-fur"), sphere);
    fur::FrameStats stats;
    const fur::Image lit = render(f, 96, 96, &stats);
    EXPECT_FALSE(hasFeature(stats, "shadow")) << stats.variant;
    f.stage.shadowMapSize = 512;
    EXPECT_EQ(furtest::maxAbsDifference(lit, render(f, 96, 96, &stats)), 0.0);
    EXPECT_EQ(stats.shadowMapDraws, 0);
    EXPECT_EQ(stats.furShadowMapDraws, 0);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).shadowMaps, 0);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).furShadowMaps, 0);

    load(*fur::findBuiltinPreset("leopard"), sphere);
    const fur::Image unlit = render(f, 96, 96);
    f.stage = keyShadowed();
    EXPECT_EQ(furtest::maxAbsDifference(unlit, render(f, 96, 96, &stats)), 0.0);
    EXPECT_EQ(stats.shadowMapDraws, 0);
    EXPECT_EQ(stats.furShadowMapDraws, 0);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).shadowMaps, 0);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).furShadowMaps, 0);

    // Lit and casting: the maps are made once and kept while the size and
    // the count of casting lights hold.
    load(*fur::findBuiltinPreset("silky-fur"), sphere);
    render(f, 96, 96, &stats);
    EXPECT_EQ(stats.shadowMapDraws, 1);
    f.model = fur::turntable(0.7);
    render(f, 96, 96, &stats);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).shadowMaps, 1);
    f.stage.lights[2].shadows = true;
    render(f, 96, 96, &stats);
    EXPECT_EQ(stats.shadowMapDraws, 2);
    EXPECT_EQ(stats.furShadowMapDraws, 2);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).shadowMaps, 2);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).furShadowMaps, 2);
}

TEST(ShadowViews, TheViewHoldsTheBoundsWithTheFiltersMarginAndLooksAlongTheLight)
{
    // Every corner of the bounds inside [0, 1]^3 with the normal offset's
    // reach to spare in u and v (2 texels), depth 0 at the light's end and 1 at the far one; a texel's
    // side the bounds' widest shadow over the texels left; a step towards
    // the light lowers the depth alone.
    fur::Bounds b;
    b.extend({-3.0, -1.0, -2.0});
    b.extend({5.0, 2.0, 1.0});
    const int size = 512;
    for (const glm::dvec3& towards :
         {glm::dvec3(0, 0, 1), glm::dvec3(1, 2, 3), glm::dvec3(-1, 0.2, -0.1), glm::dvec3(0.05, 0, 1)}) {
        const glm::dvec3 l = glm::normalize(towards);
        const fur::ShadowView v = fur::fitShadowView(b, l, size);
        double lo = 1.0, hi = 0.0, nearest = 1.0, farthest = 0.0;
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 s = glm::dvec3(v.fromWorld * glm::dvec4(b.corner(i), 1.0));
            lo = std::min({lo, s.x, s.y});
            hi = std::max({hi, s.x, s.y});
            nearest = std::min(nearest, s.z);
            farthest = std::max(farthest, s.z);
        }
        const double margin = std::ceil(fur::kShadowNormalOffsetTexels) / size;
        EXPECT_NEAR(lo, margin, 1e-9) << "the widest side's margin";
        EXPECT_LE(hi, 1.0 - margin + 1e-9);
        EXPECT_NEAR(nearest, 0.0, 1e-12);
        EXPECT_NEAR(farthest, 1.0, 1e-12);
        const glm::dvec3 a = glm::dvec3(v.fromWorld * glm::dvec4(0.5, 0.5, 0.5, 1.0));
        const glm::dvec3 c = glm::dvec3(v.fromWorld * glm::dvec4(glm::dvec3(0.5) + l, 1.0));
        EXPECT_NEAR(c.x, a.x, 1e-12);
        EXPECT_NEAR(c.y, a.y, 1e-12);
        EXPECT_LT(c.z, a.z);
        // A unit step across the light is 1 / texel texels.
        const glm::dvec3 across = glm::normalize(glm::cross(l, glm::dvec3(0.3, -0.7, 0.2)));
        const glm::dvec3 d = glm::dvec3(v.fromWorld * glm::dvec4(glm::dvec3(0.5) + across, 1.0));
        EXPECT_NEAR(glm::length(glm::dvec2(d - a)) * size, 1.0 / v.texel, 1e-6);
    }
}

TEST_F(ShadowMaps, TheMapHoldsTheBodysDepthFromTheLight)
{
    // The sphere (radius 25, at the origin) under the default stage, the
    // key light casting: its map's centre holds the depth of the sphere's
    // point nearest the light, 25 L, in the view fitted round the sphere's
    // bounds grown by the fur's reach; its corners nothing (1); the fill
    // light, not casting, has no map.
    const fur::Mesh sphere = fur::makeUvSphere();
    const fur::Preset p = *fur::findBuiltinPreset("silky-fur");
    load(p, sphere);
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    render(f, 96, 96);
    const int size = 65; // an odd size: a texel at the very centre
    const fur::Image map = fur::diagnostics(*m_renderer).shadowMap(0, size);
    ASSERT_EQ(map.width, size);
    EXPECT_TRUE(fur::diagnostics(*m_renderer).shadowMap(1, size).empty());
    const glm::dvec3 l =
        fur::lightDirection(f.stage.lights[0], f.camera.eye, f.camera.target, f.camera.up, glm::dmat3(1.0));
    const fur::Bounds grown = sphere.bounds().grown(fur::furReach(p, 1.0, f.furScale));
    const fur::ShadowView view =
        fur::fitShadowView(grown.transformed(glm::dmat4(glm::dmat3(f.model))), l, fur::kDefaultShadowMapSize);
    const glm::dvec3 nearest = glm::dvec3(view.fromWorld * glm::dvec4(25.0 * l, 1.0));
    std::cout << "[ measure  ] the map's centre " << map.at(size / 2, size / 2, 0)
              << ", the sphere's nearest point " << nearest.z << "\n";
    // The map's centre is the view's; the nearest point lies there to a texel.
    EXPECT_NEAR(nearest.x, 0.5, 1e-9);
    EXPECT_NEAR(map.at(size / 2, size / 2, 0), nearest.z, 2e-3);
    EXPECT_EQ(map.at(0, 0, 0), 1.0f);
    EXPECT_EQ(map.at(size - 1, size - 1, 0), 1.0f);
}
