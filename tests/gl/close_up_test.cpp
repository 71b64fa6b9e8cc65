// Close-ups add shells (docs/preset-format.md, "Close-ups add shells"):
// where the fur is deeper on screen than lod.maxPixelsPerShell a shell, the
// plan draws more, opacity corrected and blended in half float, and the
// frame comes closer to the converged fur than the authored count's; the
// GPU still matches the reference there, and the demo's views are unchanged.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_metrics.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/shell_plan.hpp>

#include <iostream>

using furtest::GlTest;

namespace {

class CloseUp : public GlTest {
protected:
    // On fur pixels: the authored count (asked for, in the 8-bit target)
    // and the rule's count, each against 256 shells blended in half float.
    struct Gain {
        double authoredDb = 0.0, ruleDb = 0.0;
        fur::FrameStats rule;
    };
    Gain measure(const fur::FrameParams& f, int authored, const std::string& name)
    {
        fur::FrameParams converged = f;
        converged.shellCount = 256;
        converged.precision = fur::BlendPrecision::Float;
        const fur::Image reference = render(converged, kSize, kSize);
        fur::FrameParams asked = f;
        asked.shellCount = authored;
        const fur::Image authoredImage = render(asked, kSize, kSize);
        Gain g;
        const fur::Image ruleImage = render(f, kSize, kSize, &g.rule);
        const float background[3] = {float(f.background.r), float(f.background.g), float(f.background.b)};
        g.authoredDb = fur::compareFurPixels(authoredImage, reference, background).within.psnr;
        g.ruleDb = fur::compareFurPixels(ruleImage, reference, background).within.psnr;
        std::cout << "[ measure  ] " << name << ": fur " << g.rule.furDepthPixels << " px deep; " << authored
                  << " authored shells " << g.authoredDb << " dB, the rule's " << g.rule.shellCount << " "
                  << g.ruleDb << " dB against 256\n";
        return g;
    }
    static constexpr int kSize = 320;
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(CloseUp, OnASphereTheRulesShellsComeCloserToTheConvergedFurByAtLeast3Db)
{
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    const fur::Mesh sphere = fur::makeUvSphere();
    load(preset, sphere);
    fur::FrameParams f;
    f.camera = fur::Camera{{0.0, -40.0, 26.0}, {0.0, 0.0, 14.0}, {0.0, 0.0, 1.0}, 16.0, 1.0, 400.0};
    f.timeSeconds = 0.3;
    const Gain g = measure(f, 20, "sphere");
    ASSERT_GE(g.rule.furDepthPixels, 300.0);
    EXPECT_TRUE(g.rule.addedShells);
    EXPECT_TRUE(g.rule.floatBlended);
    EXPECT_EQ(g.rule.shellCount, fur::closeUpShellCount(preset, g.rule.furDepthPixels));
    EXPECT_GE(g.ruleDb, g.authoredDb + 3.0);
    // The reference plans the same shells: the GPU matches it there.
    EXPECT_TRUE(furMatchesReference(preset, sphere, fur::loadMaterialTextures(preset.textures, ""), f,
                                    "close-up-sphere", nullptr, kSize));
}

TEST_F(CloseUp, OnASkinnedMeshTheRulesShellsComeCloserToTheConvergedFurByAtLeast3Db)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.shells.thickness *= 0.02; // the demo's fur on a 2 m tube
    preset.wind.waveScale *= 0.02;
    load(preset, im.mesh);
    fur::FrameParams f;
    f.pose = im.rig.pose(0, 0.7);
    // Up close on the bent tube's middle, from its side, a narrow view.
    f.camera = fur::Camera{{0.9, 0.9, 0.0}, {0.0, 0.9, 0.0}, {0.0, 1.0, 0.0}, 6.0, 0.05, 20.0};
    f.timeSeconds = 0.3;
    const Gain g = measure(f, 20, "skinned tube");
    ASSERT_GE(g.rule.furDepthPixels, 300.0);
    EXPECT_TRUE(g.rule.addedShells);
    EXPECT_NE(g.rule.variant.find("+skin"), std::string::npos);
    EXPECT_GE(g.ruleDb, g.authoredDb + 3.0);
    EXPECT_TRUE(furMatchesReference(preset, im.mesh, fur::loadMaterialTextures(preset.textures, ""), f,
                                    "close-up-skinned", nullptr, kSize));
}

TEST_F(CloseUp, ABarePropAroundTheEyeAddsNoShells)
{
    // The tube standing on its 40 x 40 platform, bare: the eye 3.4 units
    // from the tube is inside the platform's bounds grown by the fur, far
    // outside the tube's fur. The fur there is about 8 px deep: no close-up.
    furtest::CylinderOptions withPlatform;
    withPlatform.platform = true;
    const fur::ImportedMesh im =
        fur::importGltf(furtest::writeBendingCylinder(m_dir.file("stand.gltf"), withPlatform));
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.shells.thickness *= 0.02; // the demo's fur on a 2 m tube
    preset.wind.waveScale *= 0.02;
    load(preset, im.mesh);
    fur::FrameParams f;
    f.bareParts = fur::bareParts(im.mesh, {}, {"Platform"});
    ASSERT_EQ(f.bareParts.size(), 1u);
    f.camera = fur::Camera{{2.5, 1.5, 2.5}, {0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}, 30.0, 0.05, 100.0};
    f.timeSeconds = 0.3;
    fur::FrameStats stats;
    render(f, kSize, kSize, &stats);
    EXPECT_LT(stats.furDepthPixels, 20.0);
    EXPECT_EQ(stats.shellCount, 20);
    EXPECT_FALSE(stats.addedShells);
    // Furred, the platform's fur is around the eye: the rule adds shells.
    fur::FrameParams furredPlatform = f;
    furredPlatform.bareParts.clear();
    fur::FrameStats furred;
    render(furredPlatform, kSize, kSize, &furred);
    EXPECT_TRUE(furred.addedShells);
    // The reference plans the same shells from the furred parts' bounds.
    EXPECT_TRUE(furMatchesReference(preset, im.mesh, fur::loadMaterialTextures(preset.textures, ""), f,
                                    "close-up-bare-prop", nullptr, kSize));
}

TEST_F(CloseUp, TheDemosViewsDrawTheAuthoredCountPixelForPixel)
{
    // The demo's camera and the reference views: the rule adds nothing, the
    // frame is the one the authored count asked for gives, in the 8-bit target.
    for (const char* id : {"leopard", "cow", "chick", "timber-wolf", "moss"}) {
        SCOPED_TRACE(id);
        const fur::Preset preset = *fur::findBuiltinPreset(id);
        load(preset);
        for (const fur::ReferenceView& v : fur::kReferenceViews) {
            const fur::FrameParams f = fur::referenceViewFrame(v);
            fur::FrameStats stats;
            const fur::Image ruled = render(f, 256, 256, &stats);
            EXPECT_FALSE(stats.addedShells) << v.name;
            EXPECT_FALSE(stats.floatBlended) << v.name;
            fur::FrameParams asked = f;
            asked.shellCount = preset.shells.layers;
            EXPECT_EQ(furtest::maxAbsDifference(ruled, render(asked, 256, 256)), 0.0) << v.name;
        }
        fur::FrameParams demo;
        fur::FrameStats stats;
        render(demo, 1280, 720, &stats);
        EXPECT_FALSE(stats.addedShells);
    }
}
