#include "gl/gl_handle.hpp"

#include <fur/error.hpp>
#include <fur/offscreen.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fur {

struct OffscreenFramebuffer::Impl {
    int width = 0, height = 0, samples = 0;
    gl::Framebuffer drawFbo, resolveFbo;
    gl::Renderbuffer colour, depth, resolveColour;
};

namespace {

void checkComplete(const char* which)
{
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error::at("offscreen framebuffer", which, "incomplete, status 0x" + std::to_string(status));
}

} // namespace

OffscreenFramebuffer::OffscreenFramebuffer(int width, int height, int samples)
    : m_impl(std::make_unique<Impl>())
{
    GLint maxSize = 0, maxSamples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (width <= 0 || height <= 0 || width > maxSize || height > maxSize)
        throw Error::at("offscreen framebuffer", std::to_string(width) + "x" + std::to_string(height),
                        "size must be 1.." + std::to_string(maxSize) + " on each side");
    Impl& d = *m_impl;
    d.width = width;
    d.height = height;
    d.samples = samples > 1 ? std::min(samples, int(maxSamples)) : 0;

    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    const auto storage = [&](const gl::Renderbuffer& rb, GLenum format, int s) {
        glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
        if (s > 1)
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, format, width, height);
        else
            glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    };
    d.colour = gl::createRenderbuffer();
    d.depth = gl::createRenderbuffer();
    storage(d.colour, GL_RGBA8, d.samples);
    storage(d.depth, GL_DEPTH_COMPONENT24, d.samples);
    d.drawFbo = gl::createFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, d.drawFbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, d.colour.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d.depth.id());
    checkComplete("draw");
    if (d.samples > 1) {
        d.resolveColour = gl::createRenderbuffer();
        storage(d.resolveColour, GL_RGBA8, 0);
        d.resolveFbo = gl::createFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, d.resolveFbo.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  d.resolveColour.id());
        checkComplete("resolve");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
}

OffscreenFramebuffer::~OffscreenFramebuffer() = default;
OffscreenFramebuffer::OffscreenFramebuffer(OffscreenFramebuffer&&) noexcept = default;
OffscreenFramebuffer& OffscreenFramebuffer::operator=(OffscreenFramebuffer&&) noexcept = default;

unsigned int OffscreenFramebuffer::framebuffer() const
{
    return m_impl->drawFbo.id();
}
int OffscreenFramebuffer::width() const
{
    return m_impl->width;
}
int OffscreenFramebuffer::height() const
{
    return m_impl->height;
}

Image OffscreenFramebuffer::read() const
{
    const Impl& d = *m_impl;
    GLint previousRead = 0, previousDraw = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
    GLuint source = d.drawFbo.id();
    if (d.samples > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, d.drawFbo.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.resolveFbo.id());
        glBlitFramebuffer(0, 0, d.width, d.height, 0, 0, d.width, d.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        source = d.resolveFbo.id();
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> bytes(std::size_t(d.width) * d.height * 4);
    glReadPixels(0, 0, d.width, d.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previousRead));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousDraw));

    // GL's first row is the bottom one; images go top row first.
    Image image(d.width, d.height, 4);
    for (int y = 0; y < d.height; ++y) {
        const std::uint8_t* row = bytes.data() + std::size_t(d.height - 1 - y) * d.width * 4;
        for (int i = 0; i < d.width * 4; ++i)
            image.pixels[std::size_t(y) * d.width * 4 + i] = float(row[i]) / 255.0f;
    }
    return image;
}

} // namespace fur
