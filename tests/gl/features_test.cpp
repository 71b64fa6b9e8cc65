// Features beyond the original demo, and the renderer's error reporting.

#include <furtest/gl_fixture.hpp>

#include "render/gl/shader_program.hpp"

#include <fur/base/error.hpp>

#include <gmock/gmock.h>

using furtest::GlTest;

namespace {

fur::FrameParams frameOn(double background)
{
    fur::FrameParams p;
    p.camera = fur::demoCamera();
    p.model = fur::turntable(0.4);
    p.background = {background, background, background, 1.0};
    return p;
}

fur::Preset stillLeopard()
{
    fur::Preset p = fur::defaultPreset();
    p.wind.waveScale = 0.0;
    p.shells.thickness = 0.6; // a long fringe, easy to measure at 320x180
    return p;
}

} // namespace

class LengthTest : public GlTest {
protected:
    // Fraction of the frame covered by translucent fur (not background, not
    // the opaque base).
    double fringe()
    {
        const auto op = furtest::opacityFrom(render(frameOn(0.0)), render(frameOn(1.0)));
        return furtest::fractionInside(op, 0.02, 0.98);
    }
    double opaque()
    {
        const auto op = furtest::opacityFrom(render(frameOn(0.0)), render(frameOn(1.0)));
        return furtest::fractionInside(op, 0.98, 1.0);
    }
};

TEST_F(LengthTest, VertexLengthFactorsScaleTheFur)
{
    fur::Preset p = stillLeopard();
    p.length.source = fur::LengthSource::Vertex;
    fur::Mesh box = fur::makeRoundedBox();
    const auto withFactor = [&](float f) {
        box.lengthFactors.assign(box.vertexCount(), f);
        load(p, box);
        return fringe();
    };
    const double none = withFactor(0.0f), normal = withFactor(1.0f), longer = withFactor(2.0f);
    EXPECT_LT(none, normal * 0.5) << "zero length: the shells collapse onto the base";
    EXPECT_GT(longer, normal * 1.2);
    // Without the vertex source the factors are ignored.
    p.length.source = fur::LengthSource::None;
    m_renderer->setPreset(p);
    EXPECT_NEAR(fringe(), normal, normal * 0.02);
}

TEST_F(LengthTest, LengthTextureScalesTheFur)
{
    fur::Preset p = stillLeopard();
    load(p);
    const double full = fringe();
    fur::MaterialTextures t = fur::loadMaterialTextures(p.textures, "");
    t.length = fur::Image(4, 4, 1);
    std::fill(t.length.pixels.begin(), t.length.pixels.end(), 0.2f);
    m_renderer->setTextures(t);
    p.length.source = fur::LengthSource::Texture;
    // A preset whose length comes from a texture names one (validatePreset);
    // the image itself is the one set above.
    p.textures.length = fur::TextureSlot::fromFile("length.png");
    m_renderer->setPreset(p);
    fur::FrameStats stats;
    render(frameOn(0.0), 32, 32, &stats);
    EXPECT_THAT(stats.variant, testing::HasSubstr("length-map"));
    EXPECT_LT(fringe(), full * 0.6);
    p.length.scale = 5.0; // 0.2 * 5 = full length again
    m_renderer->setPreset(p);
    EXPECT_NEAR(fringe(), full, full * 0.05);
}

TEST_F(GlTest, UvTilingRepeatsTheTexture)
{
    fur::Preset p = stillLeopard();
    load(p);
    const fur::Image once = render(frameOn(0.3));
    p.textures.uvScale = {3.0, 3.0};
    m_renderer->setPreset(p);
    const fur::Image tiled = render(frameOn(0.3));
    EXPECT_GT(furtest::maxAbsDifference(once, tiled), 0.2);
    // An offset of a whole tile is no change at all (REPEAT wrap).
    p.textures.uvScale = {1.0, 1.0};
    p.textures.uvOffset = {1.0, -2.0};
    m_renderer->setPreset(p);
    EXPECT_LT(furtest::maxAbsDifference(once, render(frameOn(0.3))), 2.5 / 255.0);
}

TEST_F(GlTest, MipmapsCanBeSwitchedWithoutReupload)
{
    fur::Preset p = stillLeopard();
    load(p);
    const auto uploads = fur::uploadCounts(*m_renderer);
    const fur::Image plain = render(frameOn(0.3));
    p.textures.mipmaps = true;
    m_renderer->setPreset(p);
    const fur::Image mipmapped = render(frameOn(0.3));
    EXPECT_GT(furtest::maxAbsDifference(plain, mipmapped), 0.0) << "the minified cube samples smaller levels";
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, uploads.textures);
}

TEST_F(GlTest, MultisampledFramebufferResolves)
{
    load(stillLeopard());
    fur::OffscreenFramebuffer fb(160, 90, 4);
    m_renderer->render(frameOn(0.3), {fb.framebuffer(), 0, 0, 160, 90});
    const fur::Image im = fb.read();
    ASSERT_EQ(im.width, 160);
    const fur::Image single = render(frameOn(0.3), 160, 90);
    // The same picture, with edges that differ where samples were averaged.
    EXPECT_GT(furtest::maxAbsDifference(im, single), 0.05);
    EXPECT_NEAR(furtest::meanChannel(im, 0), furtest::meanChannel(single, 0), 0.01);
}

TEST_F(GlTest, ShaderErrorsNameTheShaderAndCarryTheLog)
{
    try {
        fur::gl::buildProgram("broken test shader",
                              "#version 330 core\nvoid main() { gl_Position = vec4(1.0) }\n",
                              "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
        FAIL() << "a broken shader compiled";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), testing::HasSubstr("broken test shader (vertex)"));
        EXPECT_THAT(e.what(), testing::HasSubstr("compile"));
        EXPECT_THAT(e.what(), testing::HasSubstr("error"));
    }
}

TEST_F(GlTest, ShaderVariantsAreCompiledOnceAndCached)
{
    fur::Preset p = stillLeopard();
    load(p);
    fur::FrameStats a, b, c;
    render(frameOn(0.3), 32, 32, &a);
    EXPECT_EQ(a.variant, "shells+packed+hidden-cull")
        << "no wind maths when the wind is off, no pow when M = N; the diffuse and mask in one read; "
           "the box is closed: its hidden shells clipped";
    p.wind.waveScale = 0.5;
    m_renderer->setPreset(p);
    fur::FrameParams f = frameOn(0.3);
    f.shellCount = 7;
    render(f, 32, 32, &b);
    EXPECT_EQ(b.variant, "shells+wind+groups+packed+hidden-cull")
        << "fewer shells than authored composite their groups";
    render(f, 32, 32, &c);
    EXPECT_EQ(c.variant, b.variant);
    f.shellCount = 40;
    render(f, 32, 32, &c);
    EXPECT_EQ(c.variant, "shells+wind+correction+packed+hidden-cull")
        << "more shells than authored: the power alone";
}

TEST_F(GlTest, ContextIsCoreProfile33OrNewer)
{
    const std::string d = fur::Renderer::contextDescription();
    EXPECT_THAT(d, testing::HasSubstr("Core Profile"));
    EXPECT_EQ(s_context->platform(), "surfaceless");
}

TEST_F(GlTest, AFailedTextureUploadKeepsThePreviousSet)
{
    const fur::Preset p = stillLeopard();
    load(p);
    const fur::Image before = render(frameOn(0.3));
    fur::MaterialTextures t;
    t.diffuse = fur::Image(8, 8, 4); // black: would change the picture
    t.alpha = fur::Image(fur::Renderer::maxTextureSize() + 1, 1, 1);
    EXPECT_THROW(m_renderer->setTextures(t), fur::Error);
    EXPECT_EQ(furtest::maxAbsDifference(before, render(frameOn(0.3))), 0.0);
}
