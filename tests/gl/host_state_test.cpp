// The renderer's GL contract with its host (docs/architecture.md, "The
// renderer's GL contract"): a host that leaves unusual state behind gets
// the same frame as a clean one, and gets its own state back.

#include <furtest/gl_fixture.hpp>

#include <fur/render/camera.hpp>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

using furtest::GlTest;

namespace {

// What a careless host might leave bound and enabled, and reads back.
struct LeftState {
    GLint readFramebuffer = 0, renderbuffer = 0, activeTexture = 0, texture2 = 0, viewport[4] = {};
    GLboolean colourMask[4] = {}, stencil = 0, srgb = 0, offset = 0, coverage = 0, scissor = 0, blend = 0;
    GLint polygonMode[2] = {}, depthFunc = 0, blendSrc = 0, unpackAlignment = 0;
    GLint packAlignment = 0, packSkipRows = 0, packBuffer = 0;
    GLdouble depthRange[2] = {};
    GLint uniformBuffers[4] = {}; // bindings 0-3: the shell colours and the fur programs' blocks
    GLint64 uniformStarts[4] = {};

    static LeftState read()
    {
        LeftState s;
        for (GLuint i = 0; i < 4; ++i) {
            glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, i, &s.uniformBuffers[i]);
            glGetInteger64i_v(GL_UNIFORM_BUFFER_START, i, &s.uniformStarts[i]);
        }
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &s.readFramebuffer);
        glGetIntegerv(GL_RENDERBUFFER_BINDING, &s.renderbuffer);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &s.activeTexture);
        glActiveTexture(GL_TEXTURE2);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &s.texture2);
        glActiveTexture(GLenum(s.activeTexture));
        glGetIntegerv(GL_VIEWPORT, s.viewport);
        glGetBooleanv(GL_COLOR_WRITEMASK, s.colourMask);
        s.stencil = glIsEnabled(GL_STENCIL_TEST);
        s.srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
        s.offset = glIsEnabled(GL_POLYGON_OFFSET_FILL);
        s.coverage = glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE);
        s.scissor = glIsEnabled(GL_SCISSOR_TEST);
        s.blend = glIsEnabled(GL_BLEND);
        glGetIntegerv(GL_POLYGON_MODE, s.polygonMode);
        glGetIntegerv(GL_DEPTH_FUNC, &s.depthFunc);
        glGetIntegerv(GL_BLEND_SRC_RGB, &s.blendSrc);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &s.unpackAlignment);
        glGetIntegerv(GL_PACK_ALIGNMENT, &s.packAlignment);
        glGetIntegerv(GL_PACK_SKIP_ROWS, &s.packSkipRows);
        glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &s.packBuffer);
        glGetDoublev(GL_DEPTH_RANGE, s.depthRange);
        return s;
    }
};

void expectSame(const LeftState& a, const LeftState& b)
{
    EXPECT_EQ(a.readFramebuffer, b.readFramebuffer);
    EXPECT_EQ(a.renderbuffer, b.renderbuffer);
    EXPECT_EQ(a.activeTexture, b.activeTexture);
    EXPECT_EQ(a.texture2, b.texture2);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(a.viewport[i], b.viewport[i]) << i;
        EXPECT_EQ(a.colourMask[i], b.colourMask[i]) << i;
    }
    EXPECT_EQ(a.stencil, b.stencil);
    EXPECT_EQ(a.srgb, b.srgb);
    EXPECT_EQ(a.offset, b.offset);
    EXPECT_EQ(a.coverage, b.coverage);
    EXPECT_EQ(a.scissor, b.scissor);
    EXPECT_EQ(a.blend, b.blend);
    EXPECT_EQ(a.polygonMode[0], b.polygonMode[0]);
    EXPECT_EQ(a.depthFunc, b.depthFunc);
    EXPECT_EQ(a.blendSrc, b.blendSrc);
    EXPECT_EQ(a.unpackAlignment, b.unpackAlignment);
    EXPECT_EQ(a.packAlignment, b.packAlignment);
    EXPECT_EQ(a.packSkipRows, b.packSkipRows);
    EXPECT_EQ(a.packBuffer, b.packBuffer);
    EXPECT_EQ(a.depthRange[0], b.depthRange[0]);
    EXPECT_EQ(a.depthRange[1], b.depthRange[1]);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(a.uniformBuffers[i], b.uniformBuffers[i]) << "uniform buffer binding " << i;
        EXPECT_EQ(a.uniformStarts[i], b.uniformStarts[i]) << "uniform buffer binding " << i;
    }
}

} // namespace

class HostContract : public GlTest {};

TEST_F(HostContract, UnusualHostStateChangesNeitherTheFrameNorItselfAfterwards)
{
    // Leopard unlit, Silky Fur lit (its first frame reads its colour
    // textures back for their sRGB copies: linear light).
    for (const char* id : {"leopard", "silky-fur"}) {
        SCOPED_TRACE(id);
        const fur::Preset preset = *fur::findBuiltinPreset(id);
        load(preset);
        fur::FrameParams f;
        f.model = fur::turntable(0.4);
        f.timeSeconds = 0.6;
        for (const fur::BlendPrecision precision :
             {fur::BlendPrecision::Target, fur::BlendPrecision::Float}) {
            SCOPED_TRACE(precision == fur::BlendPrecision::Target ? "8-bit blending" : "float blending");
            f.precision = precision;
            const fur::Image clean = render(f, 160, 90);

            // The host's leftovers: another framebuffer bound for reading, a
            // renderbuffer, a texture on unit 2 with unit 5 active, two colour
            // channels masked, a stencil test that passes nothing, sRGB writes,
            // a polygon offset, alpha-to-coverage, a scissor box, odd blending
            // and depth, wireframe polygons, a narrowed depth range, buffers
            // of its own on uniform bindings 1-3 (one as a range).
            fur::OffscreenFramebuffer other(8, 8);
            fur::OffscreenFramebuffer target(160, 90);
            GLuint renderbuffer = 0, texture = 0, uniforms = 0;
            glGenBuffers(1, &uniforms);
            glBindBuffer(GL_UNIFORM_BUFFER, uniforms);
            glBufferData(GL_UNIFORM_BUFFER, 4096, nullptr, GL_STATIC_DRAW);
            glBindBufferBase(GL_UNIFORM_BUFFER, 1, uniforms);
            glBindBufferRange(GL_UNIFORM_BUFFER, 2, uniforms, 256, 1024);
            glBindBufferBase(GL_UNIFORM_BUFFER, 3, uniforms);
            glGenRenderbuffers(1, &renderbuffer);
            glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
            glGenTextures(1, &texture);
            glActiveTexture(GL_TEXTURE2);
            glBindTexture(GL_TEXTURE_2D, texture);
            glActiveTexture(GL_TEXTURE5);
            glBindFramebuffer(GL_READ_FRAMEBUFFER, other.framebuffer());
            glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
            glEnable(GL_STENCIL_TEST);
            glStencilFunc(GL_NEVER, 0, 0xff);
            glEnable(GL_FRAMEBUFFER_SRGB);
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(4.0f, 4.0f);
            glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
            glEnable(GL_SCISSOR_TEST);
            glScissor(3, 3, 5, 5);
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            glDepthFunc(GL_GREATER);
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glDepthRange(0.25, 0.5);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
            // Pixel transfers of its own: rows packed by 8, three skipped, into a buffer.
            GLuint packBuffer = 0;
            glGenBuffers(1, &packBuffer);
            glBindBuffer(GL_PIXEL_PACK_BUFFER, packBuffer);
            glBufferData(GL_PIXEL_PACK_BUFFER, 64, nullptr, GL_STREAM_READ);
            glPixelStorei(GL_PACK_ALIGNMENT, 8);
            glPixelStorei(GL_PACK_SKIP_ROWS, 3);
            glViewport(1, 2, 3, 4);
            const LeftState before = LeftState::read();

            // A renderer made, loaded and drawing its first frame under all of it.
            fur::Renderer fresh;
            fresh.setPreset(preset);
            fresh.setMesh(fur::makeRoundedBox());
            fresh.setTextures(fur::loadMaterialTextures(preset.textures, ""));
            fresh.render(f, {target.framebuffer(), 0, 0, 160, 90});
            const LeftState after = LeftState::read();
            expectSame(before, after);

            // Back to a clean host before reading the frame back.
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glDisable(GL_STENCIL_TEST);
            glDisable(GL_FRAMEBUFFER_SRGB);
            glDisable(GL_POLYGON_OFFSET_FILL);
            glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
            glDisable(GL_SCISSOR_TEST);
            glDisable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ZERO);
            glDepthFunc(GL_LESS);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glDepthRange(0.0, 1.0);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
            glPixelStorei(GL_PACK_ALIGNMENT, 4);
            glPixelStorei(GL_PACK_SKIP_ROWS, 0);
            glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
            glDeleteBuffers(1, &packBuffer);
            glActiveTexture(GL_TEXTURE0);
            glBindRenderbuffer(GL_RENDERBUFFER, 0);
            glDeleteRenderbuffers(1, &renderbuffer);
            glDeleteTextures(1, &texture);
            glDeleteBuffers(1, &uniforms);
            EXPECT_EQ(furtest::maxAbsDifference(target.read(), clean), 0.0);
        }
    }
}
