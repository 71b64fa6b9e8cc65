#include <fur/material/material_textures.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/prefiltered_shells.hpp>
#include <fur/render/shell_model.hpp>
#include <fur/render/shell_plan.hpp>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace {

const fur::Bounds kBox{glm::dvec3(-25.0), glm::dvec3(25.0)};

fur::FrameParams demoAt(double distanceFactor)
{
    fur::FrameParams p;
    p.camera = fur::demoCamera();
    p.camera.eye *= distanceFactor;
    return p;
}

fur::Preset withLod(fur::Preset p)
{
    p.lod.enabled = true;
    return p;
}

} // namespace

TEST(ShellPlan, AdaptiveCountIsBoundedAndMonotone)
{
    fur::LodSettings lod;
    lod.minShells = 4;
    lod.shellsPerPixel = 2.0;
    int previous = 0;
    for (double depth = 0.0; depth < 40.0; depth += 0.25) {
        const int m = fur::adaptiveShellCount(lod, 20, depth, true);
        EXPECT_GE(m, 4);
        EXPECT_LE(m, 20);
        EXPECT_GE(m, previous);
        previous = m;
    }
    EXPECT_EQ(fur::adaptiveShellCount(lod, 20, 3.0, true), 6);
    EXPECT_EQ(fur::adaptiveShellCount(lod, 20, 5.0, true), 10) << "half the authored count, grouped";
    EXPECT_EQ(fur::adaptiveShellCount(lod, 20, 5.25, true), 20) << "more than half: the authored count";
    EXPECT_EQ(fur::adaptiveShellCount(lod, 20, 5.25, false), 11) << "plain shells are not capped";
    EXPECT_EQ(fur::adaptiveShellCount(lod, 3, 0.0, true), 3)
        << "never more than authored, even below the minimum";
    EXPECT_EQ(fur::adaptiveShellCount(lod, 20, std::nan(""), true), 20);
    // Monotone without the cap too.
    int plainPrevious = 0;
    for (double depth = 0.0; depth < 40.0; depth += 0.25) {
        const int m = fur::adaptiveShellCount(lod, 20, depth, false);
        EXPECT_GE(m, plainPrevious);
        plainPrevious = m;
    }
}

TEST(ShellPlan, FewerShellsFartherAwayAndOnSmallerViewports)
{
    const fur::Preset p = withLod(fur::defaultPreset());
    const fur::ContentMaxima maxima;
    int previous = 1 << 30;
    for (double f : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 128.0}) {
        const fur::ShellPlan plan = fur::planShells(p, demoAt(f), kBox, kBox, maxima, 1280, 720);
        EXPECT_TRUE(plan.adaptive);
        EXPECT_LE(plan.drawn, previous) << f;
        previous = plan.drawn;
    }
    EXPECT_EQ(previous, 1) << "far enough away, one prefiltered shell";
    fur::Preset viewRay = p;
    viewRay.lod.prefilterDepth = 0.0; // the view-ray groups' rule alone
    EXPECT_EQ(fur::planShells(viewRay, demoAt(128.0), kBox, kBox, maxima, 1280, 720).drawn, p.lod.minShells)
        << "far enough away, the minimum";
    previous = 1 << 30;
    for (int h : {2160, 720, 240, 60, 16}) {
        const fur::ShellPlan plan = fur::planShells(p, demoAt(4.0), kBox, kBox, maxima, h * 16 / 9, h);
        EXPECT_LE(plan.drawn, previous) << h;
        previous = plan.drawn;
    }
}

TEST(ShellPlan, LodOffOrAnOverrideGiveExactCounts)
{
    const fur::Preset p = fur::defaultPreset();
    ASSERT_FALSE(p.lod.enabled) << "built-in presets keep the demo's exact count";
    const fur::ContentMaxima maxima;
    for (double f : {0.5, 8.0, 64.0})
        EXPECT_EQ(fur::planShells(p, demoAt(f), kBox, kBox, maxima, 320, 180).drawn, 20);
    fur::FrameParams params = demoAt(64.0);
    params.shellCount = 33;
    EXPECT_EQ(fur::planShells(withLod(p), params, kBox, kBox, maxima, 320, 180).drawn, 33);
}

TEST(ShellPlan, TrailingInvisibleShellsAreTrimmed)
{
    fur::Preset p = fur::defaultPreset();
    p.ramp = {{{0.0, {1, 1, 1, 1}}, {0.5, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0}}},
              fur::RampInterpolation::Linear};
    const fur::ContentMaxima maxima;
    // Shell i has alpha > 0 while i / 20 < 0.5: shells 0..9.
    EXPECT_EQ(fur::visibleShellCount(p, 20, maxima), 10);
    EXPECT_EQ(fur::visibleShellCount(fur::defaultPreset(), 20, maxima), 20) << "the demo's ramp ends at 1";
    fur::ContentMaxima noMask;
    noMask.mask = 0.0;
    EXPECT_EQ(fur::visibleShellCount(fur::defaultPreset(), 20, noMask), 0);
    fur::ContentMaxima noLength;
    noLength.length = 0.0;
    EXPECT_EQ(fur::visibleShellCount(fur::defaultPreset(), 20, noLength), 20)
        << "collapsed shells still show on an open mesh seen from behind";
    // 5 drawn of 20 stand for groups of 4 authored shells: shells 8..11 are
    // drawn shell 2, which shows through its shells 8 and 9.
    EXPECT_EQ(fur::visibleShellCount(p, 5, maxima), 3);
    // 15 of 20: groups begin at ceil(4k / 3), drawn shell 6 holds shells 8 and 9.
    EXPECT_EQ(fur::visibleShellCount(p, 15, maxima), 7);
    fur::Preset uncorrected = p;
    uncorrected.shells.opacityCorrection = false;
    // Not grouped: shell i has alpha > 0 while i / 15 < 0.5.
    EXPECT_EQ(fur::visibleShellCount(uncorrected, 15, maxima), 8);
    // An invisible shell in the middle still writes depth: it is kept.
    p.ramp = {{{0.0, {1, 1, 1, 1}}, {0.3, {1, 1, 1, 0}}, {0.6, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}},
              fur::RampInterpolation::Linear};
    EXPECT_EQ(fur::visibleShellCount(p, 20, maxima), 20);
}

TEST(ShellPlan, TheFursReachIsItsLengthAndSwayInTheMeshsUnits)
{
    // Leopard: 20 shells of 0.15 and a sway of 0.5 on each axis (no steady
    // wind): 3 + sqrt(3) x 0.5 preset units; at length scale 2, the longest
    // length factor 1.5 and 0.01 mesh units per preset unit, 0.116 units.
    fur::Preset leopard = *fur::findBuiltinPreset("leopard");
    ASSERT_EQ(leopard.shells.layers, 20);
    ASSERT_EQ(leopard.shells.thickness, 0.15);
    ASSERT_EQ(leopard.wind.waveScale, 0.5);
    ASSERT_EQ(leopard.wind.strength, 0.0);
    leopard.length.scale = 2.0;
    const double reach = (20 * 0.15 + std::sqrt(3.0) * 0.5) * 2.0 * 1.5 * 0.01;
    EXPECT_NEAR(fur::furReach(leopard, 1.5, 0.01), reach, 1e-12);
    EXPECT_EQ(fur::furBounds(leopard, kBox, 1.5, 0.01).max,
              kBox.max + glm::dvec3(fur::furReach(leopard, 1.5, 0.01)));
}

TEST(ShellPlan, TheFursReachHoldsTheLongestMotionBend)
{
    // Leopard's 3 + sqrt(3) x 0.5 with motion on: the tips lag up to maxBend
    // (10 preset units by default, three times its fur) further, however
    // fast the surface moves; with motion off (strength 0) nothing is added.
    fur::Preset leopard = *fur::findBuiltinPreset("leopard");
    const double still = 20 * 0.15 + std::sqrt(3.0) * 0.5;
    EXPECT_NEAR(fur::furReach(leopard, 1.0), still, 1e-12);
    leopard.motion.strength = 0.1;
    ASSERT_EQ(leopard.motion.maxBend, 10.0);
    EXPECT_NEAR(fur::furReach(leopard, 1.0), still + 10.0, 1e-12);
    // In the mesh's units: the bend scales with the length factor and fur scale as the strand does.
    leopard.motion.maxBend = 4.0;
    EXPECT_NEAR(fur::furReach(leopard, 1.5, 0.01), (still + 4.0) * 1.5 * 0.01, 1e-12);
    leopard.motion.maxBend = 0.0; // a bend of at most 0 is off
    EXPECT_NEAR(fur::furReach(leopard, 1.0), still, 1e-12);
}

TEST(ShellPlan, MaximaFollowTheLengthSource)
{
    fur::Image mask(2, 1, 1);
    mask.pixels = {0.25f, 0.5f};
    fur::Image length(1, 1, 1);
    length.pixels = {0.0f};
    const fur::TextureMaxima t = fur::textureMaxima({}, mask, length);
    EXPECT_EQ(t.mask, 0.5);
    EXPECT_EQ(t.diffuseAlpha, 1.0);
    fur::Preset p = fur::defaultPreset();
    EXPECT_EQ(fur::contentMaxima(p, t, true, 3.0).length, 1.0);
    p.length.source = fur::LengthSource::Vertex;
    EXPECT_EQ(fur::contentMaxima(p, t, true, 3.0).length, 3.0);
    p.length.source = fur::LengthSource::Texture;
    EXPECT_EQ(fur::contentMaxima(p, t, true, 3.0).length, 0.0);
}

TEST(ShellPlan, ABarePropAroundTheEyeNeitherAddsShellsNorPutsTheEyeInTheFur)
{
    // The demo box furred, standing in a bare room 1000 wide: the eye at the
    // demo's distance is inside the room's bounds, outside the fur's.
    const fur::Preset p = fur::defaultPreset();
    const fur::ContentMaxima maxima;
    const fur::Bounds room{glm::dvec3(-500.0), glm::dvec3(500.0)};
    const fur::ShellPlan alone = fur::planShells(p, demoAt(1.0), kBox, kBox, maxima, 1280, 720);
    const fur::ShellPlan inRoom = fur::planShells(p, demoAt(1.0), room, kBox, maxima, 1280, 720);
    EXPECT_TRUE(inRoom.eyeOutsideFur);
    EXPECT_EQ(inRoom.furDepthPixels, alone.furDepthPixels) << "the fur's depth is the furred box's";
    EXPECT_EQ(inRoom.drawn, 20);
    EXPECT_FALSE(inRoom.added);
    // Were the room furred, the eye would be in its fur: the depth at the
    // near plane, shells added (the close-up rule's cap, 4 x 20).
    const fur::ShellPlan furredRoom = fur::planShells(p, demoAt(1.0), room, room, maxima, 1280, 720);
    EXPECT_FALSE(furredRoom.eyeOutsideFur);
    EXPECT_EQ(furredRoom.drawn, fur::closeUpShellCap(p.lod, 20));
    // Culling follows every drawn part: looking away from the box into the
    // room draws the room, so nothing is culled; without the room the fur is.
    fur::FrameParams away = demoAt(1.0);
    away.camera.target = away.camera.eye * 2.0;
    EXPECT_FALSE(fur::planShells(p, away, room, kBox, maxima, 1280, 720).culled);
    EXPECT_TRUE(fur::planShells(p, away, kBox, kBox, maxima, 1280, 720).culled);
}

TEST(ShellPlan, FurBehindOrBesideTheCameraIsCulled)
{
    const fur::Preset p = fur::defaultPreset();
    const fur::ContentMaxima maxima;
    EXPECT_FALSE(fur::planShells(p, demoAt(1.0), kBox, kBox, maxima, 320, 180).culled);
    fur::FrameParams behind = demoAt(1.0);
    behind.camera.target = behind.camera.eye * 2.0; // looking away from the box
    const fur::ShellPlan plan = fur::planShells(p, behind, kBox, kBox, maxima, 320, 180);
    EXPECT_TRUE(plan.culled);
    EXPECT_EQ(plan.instances, 0);
    fur::FrameParams beside = demoAt(1.0);
    beside.model = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 400.0, 0.0));
    EXPECT_TRUE(fur::planShells(p, beside, kBox, kBox, maxima, 320, 180).culled);
    // The eye inside the fur's bounds is never culled.
    fur::FrameParams inside = demoAt(1.0);
    inside.camera.eye = glm::dvec3(0.0, 0.0, 26.0);
    inside.camera.nearPlane = 0.1;
    EXPECT_FALSE(fur::planShells(p, inside, kBox, kBox, maxima, 320, 180).culled);
}

TEST(ShellPlan, FurDepthFollowsViewDepthAndModelScale)
{
    const fur::Camera cam = fur::demoCamera();
    const double d = fur::projectedFurDepthPixels(cam, kBox, 3.0, 720);
    EXPECT_GT(d, 0.0);
    EXPECT_NEAR(fur::projectedFurDepthPixels(cam, kBox, 6.0, 720), 2.0 * d, 1e-9);
    fur::Preset p = fur::defaultPreset();
    p.lod.enabled = true;
    fur::FrameParams f = demoAt(8.0);
    const fur::ShellPlan plain = fur::planShells(p, f, kBox, kBox, {}, 1280, 720);
    // Scaling the model by 2 about the box centre doubles the fur's length on screen
    // (the box grows too, so it also comes nearer: at least double).
    f.model = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
    const fur::ShellPlan scaled = fur::planShells(p, f, kBox, kBox, {}, 1280, 720);
    EXPECT_GE(scaled.furDepthPixels, 2.0 * plain.furDepthPixels);
}

TEST(ShellPlan, ThePresetsDrawnCountSamplesTheSameFur)
{
    fur::Preset p;
    p.shells.count = 64;
    const fur::ContentMaxima maxima;
    // The preset's count, over the LOD rule; an override over both.
    p.lod.enabled = true;
    EXPECT_EQ(fur::planShells(p, demoAt(1.0), kBox, kBox, maxima, 320, 180).drawn, 64);
    fur::FrameParams overridden = demoAt(1.0);
    overridden.shellCount = 8;
    EXPECT_EQ(fur::planShells(p, overridden, kBox, kBox, maxima, 320, 180).drawn, 8);
    // The fur's length is the authored one whatever is drawn.
    const fur::ShellFrame drawn64 = fur::shellFrame(p, 0.0, 64);
    EXPECT_NEAR(drawn64.spacing * 64, p.shells.length(), 1e-12);
}

TEST(ShellPlan, PrefilteredCountsWorkedByHand)
{
    fur::LodSettings lod; // 4.5 px deep at most, 1.5 px a shell
    ASSERT_EQ(lod.prefilterDepth, 4.5);
    ASSERT_EQ(lod.prefilterParallax, 1.5);
    EXPECT_EQ(fur::prefilteredShellCount(lod, 20, 0.0), 1);
    EXPECT_EQ(fur::prefilteredShellCount(lod, 20, 1.5), 1);
    EXPECT_EQ(fur::prefilteredShellCount(lod, 20, 1.51), 2);
    EXPECT_EQ(fur::prefilteredShellCount(lod, 20, 4.24), 3); // Leopard in fur bench's far view
    EXPECT_EQ(fur::prefilteredShellCount(lod, 20, 4.5), 3);
    EXPECT_EQ(fur::prefilteredShellCount(lod, 20, 4.51), 0) << "deeper than prefilterDepth";
    EXPECT_EQ(fur::prefilteredShellCount(lod, 3, 4.5), 0) << "ceil(4.5 / 1.5) = 3 is not fewer than 3";
    EXPECT_EQ(fur::prefilteredShellCount(lod, 4, 4.5), 3);
    EXPECT_EQ(fur::prefilteredShellCount(lod, 20, std::nan("")), 0);
    fur::LodSettings off = lod;
    off.prefilterParallax = 0.0;
    EXPECT_EQ(fur::prefilteredShellCount(off, 20, 1.0), 0);
}

TEST(ShellPlan, TheLodChoiceIsMonotoneInTheFurDepth)
{
    // Every built-in preset with its rule on, and the rule's settings
    // pushed about: the count never falls as the fur gets deeper, and once
    // it is not prefiltered it never is again.
    std::vector<fur::Preset> presets;
    for (const fur::BuiltinPreset& b : fur::builtinPresets())
        presets.push_back(withLod(*fur::findBuiltinPreset(b.id)));
    fur::Preset many = presets.front();
    many.shells.layers = 64; // deeper than prefiltered: view-ray groups, not the authored count
    presets.push_back(many);
    fur::Preset sparse = presets.front();
    sparse.lod.shellsPerPixel = 0.1; // the view-ray rule's count below the prefiltered one's
    sparse.lod.prefilterParallax = 0.25;
    sparse.lod.prefilterDepth = 40.0;
    presets.push_back(sparse);
    for (const fur::Preset& preset : presets) {
        SCOPED_TRACE(preset.name);
        fur::LodChoice previous{0, true};
        bool anyPrefiltered = false;
        for (double depth = 0.0; depth < 120.0; depth += 0.01) {
            const fur::LodChoice c = fur::lodChoice(preset, depth);
            ASSERT_GE(c.drawn, previous.drawn) << depth;
            ASSERT_TRUE(previous.prefiltered || !c.prefiltered) << depth;
            ASSERT_LE(c.drawn, preset.shells.layers);
            ASSERT_GE(c.drawn, 1);
            anyPrefiltered = anyPrefiltered || c.prefiltered;
            previous = c;
        }
        EXPECT_EQ(anyPrefiltered, fur::prefilterable(preset));
        EXPECT_EQ(previous.drawn, preset.shells.layers) << "deep fur: the authored count";
    }
    // Worked by hand: 64 layers at 6 px, past the 4.5 px of prefiltered
    // shells: ceil(4 x 6) = 24 view-ray groups (not more than half of 64).
    EXPECT_EQ(fur::lodChoice(many, 6.0), (fur::LodChoice{24, false}));
    // Leopard's 20 there: 24 is more than half, so the authored count.
    EXPECT_EQ(fur::lodChoice(presets.front(), 6.0), (fur::LodChoice{20, false}));
    // Just past the limit the prefiltered count's most, 3, is the floor.
    fur::Preset shallowRule = many;
    shallowRule.lod.shellsPerPixel = 0.1;
    shallowRule.lod.minShells = 1;
    EXPECT_EQ(fur::lodChoice(shallowRule, 4.6), (fur::LodChoice{3, false}));
    EXPECT_EQ(fur::lodChoice(shallowRule, 4.5), (fur::LodChoice{3, true, true}));
    // Stacked from kStackedFromLayers (2) layers on: ceil(3.1 / 1.5) = 3,
    // ceil(1.6 / 1.5) = 2, ceil(1.5 / 1.5) = 1 (one layer: nothing to stack).
    EXPECT_EQ(fur::lodChoice(shallowRule, 3.1), (fur::LodChoice{3, true, true}));
    EXPECT_EQ(fur::lodChoice(shallowRule, 1.6), (fur::LodChoice{2, true, true}));
    EXPECT_EQ(fur::lodChoice(shallowRule, 1.5), (fur::LodChoice{1, true, false}));
}

TEST(ShellPlan, OnlyPlainCorrectedPresetsArePrefiltered)
{
    const fur::Preset leopard = *fur::findBuiltinPreset("leopard");
    EXPECT_TRUE(fur::prefilterable(leopard));
    EXPECT_FALSE(fur::prefilterable(*fur::findBuiltinPreset("silky-fur"))) << "lit";
    fur::Preset shaped = leopard;
    shaped.strand.rootThickness = 0.5;
    ASSERT_TRUE(shaped.strand.shaped());
    EXPECT_FALSE(fur::prefilterable(shaped));
    fur::Preset uncorrected = leopard;
    uncorrected.shells.opacityCorrection = false;
    EXPECT_FALSE(fur::prefilterable(uncorrected));
    fur::Preset meshColour = leopard;
    meshColour.textures.diffuse.kind = fur::TextureSlot::Kind::Mesh;
    EXPECT_FALSE(fur::prefilterable(meshColour));
    // An override asks for them; the plan grants it only where it can.
    fur::FrameParams f = demoAt(6.0);
    f.shellCount = 3;
    f.prefiltered = true;
    EXPECT_TRUE(fur::planShells(leopard, f, kBox, kBox, {}, 1280, 720).prefiltered);
    EXPECT_FALSE(fur::planShells(uncorrected, f, kBox, kBox, {}, 1280, 720).prefiltered);
    f.shellCount = leopard.shells.layers;
    EXPECT_FALSE(fur::planShells(leopard, f, kBox, kBox, {}, 1280, 720).prefiltered)
        << "not fewer than authored";
}

TEST(ShellPlan, CloseUpsAddShellsFromTheThresholdOnUpToTheCap)
{
    // Leopard's 20 shells at 4 px a shell: up to 80 px deep the authored
    // count, then ceil(depth / 4), at most 4 x 20.
    fur::Preset p = *fur::findBuiltinPreset("leopard");
    EXPECT_EQ(fur::closeUpShellCount(p, 0.0), 20);
    EXPECT_EQ(fur::closeUpShellCount(p, 80.0), 20);
    EXPECT_EQ(fur::closeUpShellCount(p, 80.5), 21);
    EXPECT_EQ(fur::closeUpShellCount(p, 200.0), 50);
    EXPECT_EQ(fur::closeUpShellCount(p, 400.0), 80);
    EXPECT_EQ(fur::closeUpShellCount(p, 1e6), 80) << "4 x authored";
    EXPECT_EQ(fur::closeUpShellCount(p, std::nan("")), 20);
    int previous = 0;
    for (double depth = 0.0; depth < 1000.0; depth += 0.5) {
        const int m = fur::closeUpShellCount(p, depth);
        ASSERT_GE(m, previous) << depth;
        previous = m;
    }
    fur::Preset capped = p;
    capped.lod.maxShells = 32;
    EXPECT_EQ(fur::closeUpShellCount(capped, 1e6), 32);
    capped.lod.maxShells = 10;
    EXPECT_EQ(fur::closeUpShellCount(capped, 1e6), 20) << "a cap below authored adds none";
    fur::Preset many = p;
    many.shells.layers = 64;
    EXPECT_EQ(fur::closeUpShellCap(many.lod, 64), 128) << "4 x 64, at most 128";
    fur::Preset off = p;
    off.lod.maxPixelsPerShell = 0.0;
    EXPECT_EQ(fur::closeUpShellCount(off, 1e6), 20);
    fur::Preset uncorrected = p;
    uncorrected.shells.opacityCorrection = false;
    EXPECT_EQ(fur::closeUpShellCount(uncorrected, 1e6), 20) << "an added shell needs the correction";
}

TEST(ShellPlan, ACloseUpAddsShellsWithTheRuleOnOrOffButNeverOverAnAskedCount)
{
    const fur::Preset p = *fur::findBuiltinPreset("leopard");
    const fur::ContentMaxima maxima;
    // The demo's view and the reference views: no shell added.
    const fur::ShellPlan demo = fur::planShells(p, demoAt(1.0), kBox, kBox, maxima, 1280, 720);
    EXPECT_EQ(demo.drawn, 20);
    EXPECT_FALSE(demo.added);
    for (const fur::ReferenceView& v : fur::kReferenceViews) {
        const fur::ShellPlan plan =
            fur::planShells(p, fur::referenceViewFrame(v), kBox, kBox, maxima, 256, 256);
        EXPECT_EQ(plan.drawn, 20) << v.name;
        EXPECT_FALSE(plan.added) << v.name;
    }
    // Close up: the rule's count, with the LOD rule off (the built-ins') or on.
    const fur::FrameParams close = demoAt(0.2);
    for (const bool lod : {false, true}) {
        SCOPED_TRACE(lod);
        fur::Preset q = p;
        q.lod.enabled = lod;
        const fur::ShellPlan plan = fur::planShells(q, close, kBox, kBox, maxima, 1280, 720);
        ASSERT_GT(plan.furDepthPixels, 80.0);
        EXPECT_EQ(plan.drawn, fur::closeUpShellCount(q, plan.furDepthPixels));
        EXPECT_GT(plan.drawn, 20);
        EXPECT_TRUE(plan.added);
        EXPECT_EQ(plan.adaptive, lod) << "the LOD rule's own choice only with the rule on";
    }
    // An asked count wins: --shells, and the preset's own shells.count.
    fur::FrameParams asked = close;
    asked.shellCount = 20;
    const fur::ShellPlan exact = fur::planShells(p, asked, kBox, kBox, maxima, 1280, 720);
    EXPECT_EQ(exact.drawn, 20);
    EXPECT_FALSE(exact.added);
    fur::Preset own = p;
    own.shells.count = 12;
    EXPECT_EQ(fur::planShells(own, close, kBox, kBox, maxima, 1280, 720).drawn, 12);
}
