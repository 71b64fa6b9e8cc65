// Work a scene does not need is skipped (docs/design.md, "Skip what a scene does not need"), and skipping
// never changes the picture.

#include <furtest/gl_fixture.hpp>

#include <algorithm>
#include <cmath>

#include <fur/image/image_metrics.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <glm/gtc/matrix_transform.hpp>

using furtest::GlTest;

namespace {

fur::FrameParams demoFrame(double time = 0.3)
{
    fur::FrameParams p;
    p.camera = fur::demoCamera();
    p.model = fur::turntable(0.5);
    p.timeSeconds = time;
    return p;
}

} // namespace

TEST_F(GlTest, TrimmedShellsChangeNothingInThePicture)
{
    fur::Preset p = fur::defaultPreset();
    // Ramp alpha reaches 0 at h = 0.5: shells 10..19 cannot show.
    p.ramp = {{{0.0, {0.6, 0.6, 0.6, 1.0}}, {0.5, {1.0, 1.0, 1.0, 0.0}}, {1.0, {1.0, 1.0, 1.0, 0.0}}},
              fur::RampInterpolation::Linear};
    load(p);
    fur::FrameStats trimmed;
    const fur::Image a = render(demoFrame(), 320, 180, &trimmed);
    EXPECT_EQ(trimmed.shellCount, 20);
    EXPECT_EQ(trimmed.shellsDrawn, 10);
    EXPECT_EQ(trimmed.shellsTrimmed, 10);
    EXPECT_EQ(trimmed.triangles, 1200u * 11u);
    fur::diagnostics(*m_renderer).setSkipInvisible(false);
    fur::FrameStats all;
    const fur::Image b = render(demoFrame(), 320, 180, &all);
    fur::diagnostics(*m_renderer).setSkipInvisible(true);
    EXPECT_EQ(all.shellsDrawn, 20);
    const double psnr = fur::compareImages(a, b).psnr;
    EXPECT_GE(psnr, 60.0);
}

TEST_F(GlTest, FurBehindTheCameraIssuesNoDraw)
{
    load(fur::defaultPreset());
    fur::FrameParams f = demoFrame();
    f.camera.target = f.camera.eye * 2.0;
    fur::FrameStats stats;
    const fur::Image im = render(f, 64, 64, &stats);
    EXPECT_TRUE(stats.culled);
    EXPECT_EQ(stats.drawCalls, 0);
    EXPECT_EQ(stats.shellsDrawn, 0);
    // Only the clear: the background everywhere.
    for (int y = 0; y < 64; y += 7)
        for (int x = 0; x < 64; x += 7)
            EXPECT_NEAR(im.at(x, y, 0), 0.3f, 1.0f / 255.0f);
}

TEST_F(GlTest, AdaptiveShellsFollowTheFursSizeOnScreen)
{
    fur::Preset p = fur::defaultPreset();
    p.lod.enabled = true;
    load(p);
    fur::FrameStats nearStats, farStats;
    render(demoFrame(), 1280, 720, &nearStats);
    fur::FrameParams far = demoFrame();
    far.camera.eye *= 20.0;
    far.camera.farPlane = 1e5;
    render(far, 320, 180, &farStats);
    EXPECT_TRUE(nearStats.adaptive);
    EXPECT_EQ(nearStats.shellsDrawn, 20) << "close up, the authored count";
    EXPECT_LT(farStats.shellsDrawn, 20);
    EXPECT_GE(farStats.shellsDrawn, 1);
    EXPECT_TRUE(farStats.prefiltered) << "shallow fur: prefiltered shells, one per 1.5 px of depth";
    EXPECT_EQ(farStats.shellCount, std::max(1, int(std::ceil(farStats.furDepthPixels / 1.5))));
    EXPECT_LT(farStats.furDepthPixels, nearStats.furDepthPixels);
    // Without prefiltering, the view-ray groups: at least the minimum.
    p.lod.prefilterDepth = 0.0;
    m_renderer->setPreset(p);
    render(far, 320, 180, &farStats);
    EXPECT_FALSE(farStats.prefiltered);
    EXPECT_LT(farStats.shellsDrawn, 20);
    EXPECT_GE(farStats.shellsDrawn, p.lod.minShells);
}

TEST_F(GlTest, UnchangedContentIsNotUploadedAgain)
{
    const fur::Preset p = fur::defaultPreset();
    load(p);
    const auto before = fur::uploadCounts(*m_renderer);
    m_renderer->setMesh(fur::makeRoundedBox());
    m_renderer->setTextures(fur::loadMaterialTextures(p.textures, ""));
    EXPECT_EQ(fur::uploadCounts(*m_renderer).meshes, before.meshes);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, before.textures);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).packedTexels, before.packedTexels);
    // One changed slot uploads that slot only, and the mask the packed texels with it.
    fur::MaterialTextures t = fur::loadMaterialTextures(p.textures, "");
    t.alpha.pixels[0] = 1.0f - t.alpha.pixels[0];
    m_renderer->setTextures(t);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, before.textures + 1);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).packedTexels, before.packedTexels + 1);
    m_renderer->setMesh(fur::makeUvSphere());
    EXPECT_EQ(fur::uploadCounts(*m_renderer).meshes, before.meshes + 1);
}

TEST_F(GlTest, FrameWouldChangeOnlyWhenSomethingDid)
{
    fur::Preset still = *fur::findBuiltinPreset("moss"); // no wind
    load(still);
    fur::OffscreenFramebuffer fb(64, 64);
    const fur::RenderTarget target{fb.framebuffer(), 0, 0, 64, 64};
    fur::FrameParams f = demoFrame(1.0);
    EXPECT_TRUE(m_renderer->frameWouldChange(f, target)) << "nothing drawn yet";
    m_renderer->render(f, target);
    EXPECT_FALSE(m_renderer->frameWouldChange(f, target));
    f.timeSeconds = 2.0;
    EXPECT_FALSE(m_renderer->frameWouldChange(f, target)) << "time moves nothing while the wind is still";
    m_renderer->setPreset(still); // the same preset again
    EXPECT_FALSE(m_renderer->frameWouldChange(f, target));
    fur::Preset windy = still;
    windy.wind.waveScale = 0.5;
    m_renderer->setPreset(windy);
    EXPECT_TRUE(m_renderer->frameWouldChange(f, target)) << "a parameter changed";
    m_renderer->render(f, target);
    EXPECT_FALSE(m_renderer->frameWouldChange(f, target));
    f.timeSeconds = 2.5;
    EXPECT_TRUE(m_renderer->frameWouldChange(f, target)) << "the wind animates";
    m_renderer->render(f, target);
    fur::FrameParams turned = f;
    turned.model = fur::turntable(1.0);
    EXPECT_TRUE(m_renderer->frameWouldChange(turned, target));
    EXPECT_TRUE(m_renderer->frameWouldChange(f, {fb.framebuffer(), 0, 0, 32, 64})) << "another viewport";
    m_renderer->setMesh(fur::makeTorus());
    EXPECT_TRUE(m_renderer->frameWouldChange(f, target)) << "another mesh";
}

TEST_F(GlTest, ALitFrameDrawnOnceDoesNotChangeAgain)
{
    // A lit frame is drawn cleared to its background decoded (linear light),
    // graded or not; what it is remembered by is the caller's frame.
    fur::Preset silky = *fur::findBuiltinPreset("silky-fur");
    silky.wind.waveScale = 0.0;
    load(silky, fur::makeUvSphere());
    fur::OffscreenFramebuffer fb(64, 64);
    const fur::RenderTarget target{fb.framebuffer(), 0, 0, 64, 64};
    fur::FrameParams f = demoFrame(1.0);
    f.background = {0.3, 0.4, 0.5, 1.0};
    m_renderer->render(f, target);
    EXPECT_FALSE(m_renderer->frameWouldChange(f, target));
    f.stage.exposure = -1.0;
    EXPECT_TRUE(m_renderer->frameWouldChange(f, target)) << "the grade changed";
    m_renderer->render(f, target);
    EXPECT_FALSE(m_renderer->frameWouldChange(f, target));
}

TEST_F(GlTest, TrimmingAndCullingAgreeWithTheReference)
{
    // The CPU reference makes the same decisions: a trimmed frame matches it
    // as closely as an untrimmed one does.
    fur::Preset p = fur::defaultPreset();
    p.ramp.stops[1].position = 0.6; // alpha 0 from h = 0.6: 8 of 20 shells trimmed
    load(p);
    const fur::Image gpu = render(demoFrame(), 256, 256);
    const fur::Image cpu = fur::renderReference(
        p, fur::makeRoundedBox(), fur::loadMaterialTextures(p.textures, ""), demoFrame(), 256, 256);
    EXPECT_GE(fur::compareImages(gpu, cpu).psnr, 42.0);
}
