#include "render/gl/framebuffer_status.hpp"
#include "render/gl/gl_handle.hpp"

#include <fur/base/error.hpp>
#include <fur/render/offscreen.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fur {

struct OffscreenFramebuffer::Impl {
    int width = 0, height = 0, samples = 0;
    ColourFormat format = ColourFormat::Rgba8;
    gl::Framebuffer drawFbo, resolveFbo;
    gl::Renderbuffer colour, depth, resolveColour;
};

OffscreenFramebuffer::OffscreenFramebuffer(int width, int height, int samples, ColourFormat format)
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
    d.format = format;
    const GLenum colourFormat = format == ColourFormat::Rgba16F ? GL_RGBA16F : GL_RGBA8;

    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    const auto storage = [&](const gl::Renderbuffer& rb, GLenum internalFormat, int s) {
        glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
        if (s > 1)
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, internalFormat, width, height);
        else
            glRenderbufferStorage(GL_RENDERBUFFER, internalFormat, width, height);
    };
    d.colour = gl::createRenderbuffer();
    d.depth = gl::createRenderbuffer();
    storage(d.colour, colourFormat, d.samples);
    storage(d.depth, GL_DEPTH_COMPONENT24, d.samples);
    d.drawFbo = gl::createFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, d.drawFbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, d.colour.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d.depth.id());
    gl::checkFramebufferComplete("offscreen framebuffer", "draw");
    if (d.samples > 1) {
        d.resolveColour = gl::createRenderbuffer();
        storage(d.resolveColour, colourFormat, 0);
        d.resolveFbo = gl::createFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, d.resolveFbo.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  d.resolveColour.id());
        gl::checkFramebufferComplete("offscreen framebuffer", "resolve");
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
    std::vector<float> values(std::size_t(d.width) * d.height * 4);
    if (d.format == ColourFormat::Rgba16F) {
        glReadPixels(0, 0, d.width, d.height, GL_RGBA, GL_FLOAT, values.data());
    } else {
        // Bytes, then exact k/255: no driver float conversion in between.
        std::vector<std::uint8_t> bytes(values.size());
        glReadPixels(0, 0, d.width, d.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        for (std::size_t i = 0; i < bytes.size(); ++i)
            values[i] = float(bytes[i]) / 255.0f;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previousRead));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousDraw));

    // GL's first row is the bottom one; images go top row first.
    Image image(d.width, d.height, 4);
    image.highDynamicRange = d.format == ColourFormat::Rgba16F;
    const std::size_t rowValues = std::size_t(d.width) * 4;
    for (int y = 0; y < d.height; ++y)
        std::copy_n(values.begin() + long(std::size_t(d.height - 1 - y) * rowValues), rowValues,
                    image.pixels.begin() + long(std::size_t(y) * rowValues));
    return image;
}

void OffscreenFramebuffer::resolveInto(const RenderTarget& target) const
{
    const Impl& d = *m_impl;
    if (target.width != d.width || target.height != d.height)
        throw Error::at("offscreen framebuffer", std::to_string(d.width) + "x" + std::to_string(d.height),
                        "cannot resolve into a " + std::to_string(target.width) + "x" +
                            std::to_string(target.height) + " viewport");
    blitInto(target, GL_NEAREST);
}

void OffscreenFramebuffer::scaleInto(const RenderTarget& target) const
{
    blitInto(target, GL_LINEAR); // GL refuses a scaled blit from a multisampled framebuffer itself
}

void OffscreenFramebuffer::blitInto(const RenderTarget& target, unsigned int filter) const
{
    const Impl& d = *m_impl;
    GLint previousRead = 0, previousDraw = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, d.drawFbo.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
    glBlitFramebuffer(0, 0, d.width, d.height, target.x, target.y, target.x + target.width,
                      target.y + target.height, GL_COLOR_BUFFER_BIT, GLenum(filter));
    if (scissor)
        glEnable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previousRead));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousDraw));
}

} // namespace fur
