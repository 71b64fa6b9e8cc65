#include "render/float_blend_target.hpp"

#include "render/gl/framebuffer_status.hpp"
#include "render/gl/shader_program.hpp"

#include <fur/base/error.hpp>

namespace fur {

namespace {

int framebufferSamples(GLuint framebuffer)
{
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous));
    return samples > 1 ? samples : 0;
}

// A single-sample half-float colour texture, read texel by texel, and a
// framebuffer drawing into it (left bound as GL_FRAMEBUFFER's).
void makeHalfFloatTarget(int width, int height, gl::Texture& texture, gl::Framebuffer& framebuffer)
{
    texture = gl::createTexture();
    glActiveTexture(GL_TEXTURE0); // a unit the state guard restores
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, width, height, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    framebuffer = gl::createFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture.id(), 0);
}

} // namespace

void FloatBlendTarget::allocate(int width, int height, int samples)
{
    if (width == m_width && height == m_height && samples == m_samples)
        return;
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    makeHalfFloatTarget(width, height, m_floatColour, m_floatFbo);

    m_depth = gl::createRenderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, m_depth.id());
    if (samples > 1) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
        m_msColour = gl::createRenderbuffer();
        glBindRenderbuffer(GL_RENDERBUFFER, m_msColour.id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA16F, width, height);
        m_drawFbo = gl::createFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, m_drawFbo.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_msColour.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth.id());
        gl::checkFramebufferComplete("float blend target", "multisampled");
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth.id());
        m_msColour.reset();
        m_drawFbo.reset();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, m_floatFbo.id());
    gl::checkFramebufferComplete("float blend target", "float");
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    m_width = width;
    m_height = height;
    m_samples = samples;
}

void FloatBlendTarget::decodeHeldInto(const RenderTarget& target, GLuint draw)
{
    if (!m_heldFbo || m_heldWidth != target.width || m_heldHeight != target.height) {
        makeHalfFloatTarget(target.width, target.height, m_heldColour, m_heldFbo);
        gl::checkFramebufferComplete("float blend target", "held colour");
        m_heldWidth = target.width;
        m_heldHeight = target.height;
    }
    if (!m_decode) {
        m_decode = gl::buildProgram("sRGB decode shader", gl::embeddedShaderSource("viewport.vert"),
                                    gl::assembleShader("srgb_decode.frag"));
        if (!m_empty)
            m_empty = gl::createVertexArray();
    }
    // The held colour, its samples resolved, then each pixel decoded into
    // every sample of the draw target.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_heldFbo.id());
    glBlitFramebuffer(target.x, target.y, target.x + target.width, target.y + target.height, 0, 0,
                      target.width, target.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw);
    glViewport(0, 0, target.width, target.height);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(m_decode.id());
    glUniform1i(glGetUniformLocation(m_decode.id(), "uHeld"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m_heldColour.id());
    glBindSampler(0, 0);
    glBindVertexArray(m_empty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

RenderTarget FloatBlendTarget::begin(const RenderTarget& target, bool copyColour, bool decodeCopied)
{
    allocate(target.width, target.height, framebufferSamples(target.framebuffer));
    const GLuint draw = m_drawFbo ? m_drawFbo.id() : m_floatFbo.id();
    if (copyColour) {
        GLint read = 0;
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
        glDisable(GL_SCISSOR_TEST);
        if (decodeCopied) {
            decodeHeldInto(target, draw);
        } else {
            glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw);
            // A multisampled source into a multisampled target of the same
            // count copies sample by sample; sizes match, so no filtering happens.
            glBlitFramebuffer(target.x, target.y, target.x + target.width, target.y + target.height, 0, 0,
                              target.width, target.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
        glDepthMask(GL_TRUE);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
    }
    return {draw, 0, 0, target.width, target.height};
}

void FloatBlendTarget::resolveInto(const RenderTarget& target, double exposureScale, ToneMapping curve,
                                   bool encodeSrgb)
{
    if (m_drawFbo) { // average the samples into the float texture first
        GLint read = 0;
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, m_drawFbo.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_floatFbo.id());
        glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
    }
    if (!m_dither) {
        m_dither = gl::buildProgram("dither resolve shader", gl::embeddedShaderSource("viewport.vert"),
                                    gl::assembleShader("dither.frag"));
        m_empty = gl::createVertexArray();
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
    glViewport(target.x, target.y, target.width, target.height);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glUseProgram(m_dither.id());
    glUniform1i(glGetUniformLocation(m_dither.id(), "uFloatColour"), 0);
    glUniform2i(glGetUniformLocation(m_dither.id(), "uOrigin"), target.x, target.y);
    glUniform1f(glGetUniformLocation(m_dither.id(), "uExposure"), float(exposureScale));
    glUniform1i(glGetUniformLocation(m_dither.id(), "uFilmic"), curve == ToneMapping::Filmic ? 1 : 0);
    glUniform1i(glGetUniformLocation(m_dither.id(), "uEncodeSrgb"), encodeSrgb ? 1 : 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m_floatColour.id());
    glBindSampler(0, 0);
    glBindVertexArray(m_empty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace fur
