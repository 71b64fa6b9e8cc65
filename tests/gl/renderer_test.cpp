#include <furtest/gl_fixture.hpp>

#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/shell_model.hpp>

#include <epoxy/gl.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

#include <gmock/gmock.h>

using furtest::GlTest;

namespace {

fur::FrameParams demoFrame(double time = 0.0, double yaw = 0.4)
{
    fur::FrameParams p;
    p.camera = fur::demoCamera();
    p.model = fur::turntable(yaw);
    p.timeSeconds = time;
    return p;
}

fur::FrameParams onBackground(fur::FrameParams p, double v)
{
    p.background = {v, v, v, 1.0};
    return p;
}

} // namespace

class BuiltinPresetRender : public GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(BuiltinPresetRender, GivesFurAroundAnOpaqueBase)
{
    const fur::Preset preset = *fur::findBuiltinPreset(GetParam());
    load(preset);
    fur::FrameStats stats;
    const fur::Image black = render(onBackground(demoFrame(), 0.0), 320, 180, &stats);
    const fur::Image white = render(onBackground(demoFrame(), 1.0));
    const fur::Image opacity = furtest::opacityFrom(black, white);
    save(black, "preset-" + GetParam());

    EXPECT_EQ(stats.shellsDrawn, preset.shells.layers);
    // The cube covers a good part of the frame with the demo camera...
    const double opaque = furtest::fractionInside(opacity, 0.98, 1.0);
    EXPECT_GT(opaque, 0.10);
    EXPECT_LT(opaque, 0.60);
    // ...and the fur makes a semi-transparent fringe around it.
    const double fringe = furtest::fractionInside(opacity, 0.02, 0.98);
    EXPECT_GT(fringe, 0.002) << "no translucent fur around the silhouette";
    // No NaN or junk in the output.
    for (float v : black.pixels)
        ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

TEST_P(BuiltinPresetRender, RootsAreDarkerThanTips)
{
    // The ramp darkens the roots (ambient occlusion): with every shell's
    // colour set to the tip colour the image is brighter, and with the root
    // colour everywhere it is darker.
    const fur::Preset preset = *fur::findBuiltinPreset(GetParam());
    const auto sorted = preset.ramp.sortedStops();
    auto withRgb = [&](const glm::dvec3& rgb) {
        fur::Preset p = preset;
        for (fur::ColourStop& s : p.ramp.stops)
            s.rgba = glm::dvec4(rgb, s.rgba.a);
        return p;
    };
    const auto lum = [](const fur::Image& im) {
        return furtest::meanChannel(im, 0) + furtest::meanChannel(im, 1) + furtest::meanChannel(im, 2);
    };
    load(preset);
    const double normal = lum(render(demoFrame()));
    m_renderer->setPreset(withRgb(glm::dvec3(sorted.back().rgba)));
    const double allTips = lum(render(demoFrame()));
    m_renderer->setPreset(withRgb(glm::dvec3(sorted.front().rgba)));
    const double allRoots = lum(render(demoFrame()));
    if (sorted.front().rgba == sorted.back().rgba)
        GTEST_SKIP() << "no ramp";
    const bool rootsDarker = sorted.front().rgba.r < sorted.back().rgba.r;
    if (rootsDarker) {
        EXPECT_LT(normal, allTips);
        EXPECT_GT(normal, allRoots);
    } else { // Chick: brightened roots
        EXPECT_GT(normal, allTips);
        EXPECT_LT(normal, allRoots);
    }
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, BuiltinPresetRender, furtest::kBuiltinPresetIds,
                         furtest::PresetIdName());

TEST_F(GlTest, PresetColoursLookLikeTheirNames)
{
    const auto meanRgb = [&](const char* id) {
        load(*fur::findBuiltinPreset(id));
        const fur::Image im = render(demoFrame(), 320, 180);
        // The centre of the frame is fur on the cube.
        double rgb[3] = {0, 0, 0};
        int n = 0;
        for (int y = 60; y < 120; ++y)
            for (int x = 130; x < 190; ++x, ++n)
                for (int c = 0; c < 3; ++c)
                    rgb[c] += im.at(x, y, c);
        return glm::dvec3(rgb[0], rgb[1], rgb[2]) / double(n);
    };
    const glm::dvec3 leopard = meanRgb("leopard");
    EXPECT_GT(leopard.r, leopard.b * 1.2) << "leopard is warm";
    const glm::dvec3 chick = meanRgb("chick");
    EXPECT_GT(chick.r, chick.b * 1.5) << "chick is yellow";
    EXPECT_GT(chick.g, chick.b * 1.3) << "chick is yellow";
    const glm::dvec3 moss = meanRgb("moss");
    EXPECT_GT(moss.g, moss.r) << "moss is green";
    EXPECT_GT(moss.g, moss.b) << "moss is green";
    const glm::dvec3 wolf = meanRgb("timber-wolf");
    EXPECT_LT(std::abs(wolf.r - wolf.b), 0.25) << "wolf is greyish";
}

TEST_F(GlTest, AllShellsInOneInstancedDraw)
{
    load(fur::defaultPreset());
    fur::FrameStats stats;
    render(demoFrame(), 64, 64, &stats);
    EXPECT_EQ(stats.instancedDrawCalls, 1);
    EXPECT_EQ(stats.drawCalls, 2); // base mesh + shells
    EXPECT_EQ(stats.shellsDrawn, 20);
    EXPECT_EQ(stats.triangles, 1200u * 21u);
}

TEST_F(GlTest, SeparateShellDrawsGiveTheSameImage)
{
    load(fur::defaultPreset());
    const fur::Image instanced = render(demoFrame(0.7));
    fur::diagnostics(*m_renderer).setSeparateShellDraws(true);
    fur::FrameStats stats;
    const fur::Image separate = render(demoFrame(0.7), 320, 180, &stats);
    EXPECT_EQ(stats.drawCalls, 21);
    EXPECT_EQ(stats.instancedDrawCalls, 0);
    EXPECT_EQ(furtest::maxAbsDifference(instanced, separate), 0.0);
}

TEST_F(GlTest, StillWindGivesIdenticalFramesAtAnyTime)
{
    load(*fur::findBuiltinPreset("moss")); // waveScale 0
    const fur::Image a = render(demoFrame(0.0));
    const fur::Image b = render(demoFrame(3.7));
    EXPECT_EQ(furtest::maxAbsDifference(a, b), 0.0);
}

TEST_F(GlTest, WindMovesTheFurAndRepeatsWithItsPeriod)
{
    fur::Preset p = fur::defaultPreset();
    p.wind.waveScale = 2.0;  // large enough to see at 320x180
    p.wind.gustPeriod = 3.0; // two wave periods: both repeat every 3 s
    load(p);
    const fur::Image a = render(demoFrame(0.4));
    const fur::Image b = render(demoFrame(0.9));
    EXPECT_GT(furtest::maxAbsDifference(a, b), 0.1);
    for (double k : {1.0, 1e3, 1e6}) {
        const fur::Image later = render(demoFrame(0.4 + k * 3.0));
        EXPECT_EQ(furtest::maxAbsDifference(a, later), 0.0) << "k = " << k;
    }
}

TEST_F(GlTest, DirectionalWindBendsTheFur)
{
    fur::Preset p = *fur::findBuiltinPreset("moss");
    load(p);
    const fur::Image still = render(demoFrame());
    p.wind.strength = 1.5;
    p.wind.direction = {0.0, 1.0, 0.0};
    m_renderer->setPreset(p);
    fur::FrameStats stats;
    const fur::Image bent = render(demoFrame(), 320, 180, &stats);
    EXPECT_THAT(stats.variant, testing::HasSubstr("wind"));
    EXPECT_GT(furtest::maxAbsDifference(still, bent), 0.1);
}

TEST_F(GlTest, MoreShellsMoreCoverageUnlessCorrected)
{
    fur::Preset p = fur::defaultPreset();
    p.wind.waveScale = 0.0;
    const auto opacityAt = [&](int shells) {
        fur::FrameParams f = demoFrame();
        f.shellCount = shells;
        const auto op = furtest::opacityFrom(render(onBackground(f, 0.0)), render(onBackground(f, 1.0)));
        return furtest::mean(op);
    };
    p.shells.opacityCorrection = false;
    load(p);
    const double rawFew = opacityAt(5), rawMany = opacityAt(40);
    EXPECT_GT(rawMany, rawFew * 1.01) << "uncorrected: more shells, more coverage";
    p.shells.opacityCorrection = true;
    m_renderer->setPreset(p);
    const double fixedFew = opacityAt(10), fixedAuthored = opacityAt(20), fixedMany = opacityAt(40);
    // Corrected coverage stays within 2% of the authored look.
    EXPECT_NEAR(fixedFew / fixedAuthored, 1.0, 0.02);
    EXPECT_NEAR(fixedMany / fixedAuthored, 1.0, 0.02);
    EXPECT_LT(std::abs(fixedMany - fixedFew), std::abs(rawMany - rawFew));
}

TEST_F(GlTest, LeavesTheCallersGlStateAsItWas)
{
    load(fur::defaultPreset());
    fur::OffscreenFramebuffer callers(100, 80);
    glBindFramebuffer(GL_FRAMEBUFFER, callers.framebuffer());
    glViewport(3, 4, 50, 60);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glActiveTexture(GL_TEXTURE1);

    glScissor(7, 8, 9, 10);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    // A host's uniform buffers: a range at binding 0 (where the grouped
    // shells' colours go) and another buffer on the generic binding.
    GLuint hostBuffers[2] = {};
    glGenBuffers(2, hostBuffers);
    glBindBuffer(GL_UNIFORM_BUFFER, hostBuffers[0]);
    glBufferData(GL_UNIFORM_BUFFER, 1024, nullptr, GL_STATIC_DRAW);
    glBindBufferRange(GL_UNIFORM_BUFFER, 0, hostBuffers[0], 256, 512);
    glBindBuffer(GL_UNIFORM_BUFFER, hostBuffers[1]);

    // Uploads may run inside a host's paint call too.
    m_renderer->setMesh(fur::makeRoundedBox());
    m_renderer->setTextures(fur::loadMaterialTextures(fur::defaultPreset().textures, ""));
    fur::OffscreenFramebuffer ours(64, 64);
    glBindFramebuffer(GL_FRAMEBUFFER, callers.framebuffer());
    m_renderer->render(demoFrame(), {ours.framebuffer(), 0, 0, 64, 64});
    fur::FrameParams grouped = demoFrame();
    grouped.shellCount = 5; // binds the shell colours' uniform block
    m_renderer->render(grouped, {ours.framebuffer(), 0, 0, 64, 64});
    GLint uniformGeneric = 0, uniform0 = 0;
    GLint64 uniform0Start = 0, uniform0Size = 0;
    glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniformGeneric);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 0, &uniform0);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_START, 0, &uniform0Start);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, 0, &uniform0Size);
    EXPECT_EQ(GLuint(uniformGeneric), hostBuffers[1]);
    EXPECT_EQ(GLuint(uniform0), hostBuffers[0]);
    EXPECT_EQ(uniform0Start, 256);
    EXPECT_EQ(uniform0Size, 512);
    glDeleteBuffers(2, hostBuffers);
    GLint scissor[4] = {}, unpack = 0;
    glGetIntegerv(GL_SCISSOR_BOX, scissor);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack);
    EXPECT_EQ(scissor[0], 7);
    EXPECT_EQ(scissor[3], 10);
    EXPECT_EQ(unpack, 8);

    GLint fbo = 0, viewport[4] = {}, src = 0, dst = 0, cull = 0, active = 0, program = -1;
    GLboolean depthMask = GL_TRUE;
    GLfloat clear[4] = {};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_BLEND_SRC_RGB, &src);
    glGetIntegerv(GL_BLEND_DST_RGB, &dst);
    glGetIntegerv(GL_CULL_FACE_MODE, &cull);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    EXPECT_EQ(GLuint(fbo), callers.framebuffer());
    EXPECT_EQ(viewport[0], 3);
    EXPECT_EQ(viewport[3], 60);
    EXPECT_TRUE(glIsEnabled(GL_BLEND));
    EXPECT_EQ(src, GL_ONE);
    EXPECT_EQ(dst, GL_ONE);
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_EQ(depthMask, GL_FALSE);
    EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
    EXPECT_EQ(cull, GL_FRONT);
    EXPECT_EQ(active, GL_TEXTURE1);
    EXPECT_EQ(program, 0);
    EXPECT_FLOAT_EQ(clear[2], 0.3f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

TEST_F(GlTest, RendersIntoASubViewportOnly)
{
    load(fur::defaultPreset());
    fur::OffscreenFramebuffer fb(200, 100);
    fur::FrameParams f = demoFrame();
    f.background = {0.0, 0.0, 1.0, 1.0};
    m_renderer->render(onBackground(f, 1.0), {fb.framebuffer(), 0, 0, 200, 100});
    m_renderer->render(f, {fb.framebuffer(), 100, 0, 100, 100}); // right half, blue
    const fur::Image im = fb.read();
    EXPECT_EQ(im.at(10, 50, 0), 1.0f) << "left half untouched";
    EXPECT_EQ(im.at(195, 5, 2), 1.0f);
    EXPECT_EQ(im.at(195, 5, 0), 0.0f);
}

TEST_F(GlTest, ParameterChangesUploadNothing)
{
    load(fur::defaultPreset());
    const auto before = fur::uploadCounts(*m_renderer);
    fur::Preset p = fur::defaultPreset();
    p.ramp.stops[0].rgba = {1.0, 0.0, 0.0, 1.0};
    p.shells.layers = 30;
    m_renderer->setPreset(p);
    render(demoFrame(), 32, 32);
    const auto after = fur::uploadCounts(*m_renderer);
    EXPECT_EQ(after.meshes, before.meshes);
    EXPECT_EQ(after.textures, before.textures);
    EXPECT_EQ(after.shellColours, before.shellColours) << "the authored count draws no groups";

    // Grouped frames (fewer shells than authored) upload the authored
    // shells' colours once per ramp, not once per frame.
    fur::FrameParams few = demoFrame();
    few.shellCount = 6;
    render(few, 32, 32);
    render(few, 32, 32);
    few.shellCount = 9;
    render(few, 32, 32);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).shellColours, after.shellColours + 1);
    p.ramp.stops[1].rgba = {0.0, 1.0, 0.0, 0.0};
    m_renderer->setPreset(p);
    render(few, 32, 32);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).shellColours, after.shellColours + 2);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, before.textures);
}

TEST_F(GlTest, ImportedStyleMeshesFarFromTheOriginKeepTheirShape)
{
    // The same box moved 1e6 units away, camera moved with it: the image is
    // the same as at the origin (positions are uploaded mesh-relative).
    fur::Preset p = fur::defaultPreset();
    load(p);
    const fur::Image atOrigin = render(demoFrame(0.3));
    fur::Mesh far = fur::makeRoundedBox();
    const glm::dvec3 offset(1e6, -2e6, 5e5);
    for (glm::vec3& v : far.positions)
        v = glm::vec3(glm::dvec3(v) + offset);
    m_renderer->setMesh(far);
    fur::FrameParams f = demoFrame(0.3, 0.0);
    // Undo the mesh offset in the model matrix, turning about the mesh centre.
    f.model = fur::turntable(0.4) * glm::translate(glm::dmat4(1.0), -offset);
    const fur::Image moved = render(f);
    // Float positions 1e6 away are quantised to 1/16 unit before upload; the
    // rounded box's 50-unit size keeps that well under a pixel here.
    EXPECT_LT(furtest::maxAbsDifference(atOrigin, moved), 0.35);
    EXPECT_LT(std::abs(furtest::meanChannel(atOrigin, 0) - furtest::meanChannel(moved, 0)), 0.01);
}

TEST_F(GlTest, SingleLayerAndStiffnessZeroAreFinite)
{
    fur::Preset p = fur::defaultPreset();
    p.shells.layers = 1;
    p.wind.stiffness = 0.0; // pow(0, 0)
    p.ramp.stops[0].rgba.a = 1.0;
    load(p);
    // A half-float target: an 8-bit one could hold neither NaN nor values
    // outside [0, 1], whatever the shader wrote.
    const fur::Image im = render(demoFrame(0.2), 320, 180, nullptr, fur::ColourFormat::Rgba16F);
    for (float v : im.pixels)
        ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v; // false for NaN too
}

TEST_F(GlTest, MirroredModelStillShowsTheOutside)
{
    load(fur::defaultPreset());
    const fur::Image normal = render(demoFrame(0.0, 0.0));
    fur::FrameParams f = demoFrame(0.0, 0.0);
    f.model = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0)); // the box is symmetric
    const fur::Image mirrored = render(f);
    // Back-face culling with the winding flipped: the front faces remain. Had
    // the front faces been culled, the base would show the far faces'
    // texture through the fur, which the reference (its own culling) does not.
    const fur::Preset preset = fur::defaultPreset();
    const fur::Image reference = fur::renderReference(
        preset, fur::makeRoundedBox(), fur::loadMaterialTextures(preset.textures, ""), f, 320, 180);
    EXPECT_GE(fur::compareImages(mirrored, reference).psnr, 42.0);
    EXPECT_LT(fur::compareImages(normal, mirrored).psnr, 30.0) << "the mirror is seen: the test can tell";
    EXPECT_GT(
        furtest::fractionInside(
            furtest::opacityFrom(render(onBackground(f, 0.0)), render(onBackground(f, 1.0))), 0.98, 1.0),
        0.1);
}

TEST_F(GlTest, AnEmptyTargetDrawsNothingInEitherPrecision)
{
    // A collapsed viewport: no frame, no float target allocated, no error.
    load(*fur::findBuiltinPreset("leopard"));
    for (const fur::BlendPrecision precision : {fur::BlendPrecision::Target, fur::BlendPrecision::Float}) {
        fur::FrameParams f;
        f.precision = precision;
        fur::FrameStats stats;
        EXPECT_NO_THROW(stats = m_renderer->render(f, {0, 0, 0, 0, 0}));
        EXPECT_FALSE(stats.floatBlended);
        EXPECT_EQ(stats.drawCalls, 0);
    }
}
