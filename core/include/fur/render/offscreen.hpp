#pragma once
// Headless OpenGL: a surfaceless EGL context (no display needed) and a
// colour+depth framebuffer to render into and read back. The CLI and the GL
// tests use these; the editor hands the renderer Qt's framebuffer instead.

#include <fur/image/image.hpp>
#include <fur/render/render_types.hpp>

#include <memory>
#include <string>

namespace fur {

class OffscreenContext {
public:
    // EGL_PLATFORM_SURFACELESS_MESA first, then the EGL device platform, then
    // the default display. OpenGL 3.3+ core profile. Throws fur::Error with
    // the EGL error when no such context can be made. The context is current
    // on the calling thread afterwards.
    OffscreenContext();
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    void makeCurrent();
    // Which EGL platform gave the context, e.g. "surfaceless".
    const std::string& platform() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

enum class ColourFormat {
    Rgba8,   // what a window shows; each blend rounds to 1/255
    Rgba16F, // half float: many faint blended shells accumulate without rounding away
};

class OffscreenFramebuffer {
public:
    // Colour in `format` and 24-bit depth; with samples > 1 a multisampled
    // framebuffer that read() resolves. Needs a current context.
    OffscreenFramebuffer(int width, int height, int samples = 0, ColourFormat format = ColourFormat::Rgba8);
    ~OffscreenFramebuffer();
    OffscreenFramebuffer(OffscreenFramebuffer&&) noexcept;
    OffscreenFramebuffer& operator=(OffscreenFramebuffer&&) noexcept;

    unsigned int framebuffer() const; // the one to draw into
    int width() const;
    int height() const;
    // 4-channel image, top row first: values k/255 for Rgba8, floats (with
    // highDynamicRange set) for Rgba16F. Waits for the GPU.
    Image read() const;
    // Copies the colour into `target`'s viewport (same size), averaging the
    // samples of a multisampled framebuffer: how a window shows a frame drawn
    // here. The caller's framebuffer bindings are kept.
    void resolveInto(const RenderTarget& target) const;
    // ... into a viewport of another size, filtered linearly (a single-sampled
    // framebuffer only): a frame drawn smaller, shown at the window's size.
    void scaleInto(const RenderTarget& target) const;

private:
    void blitInto(const RenderTarget& target, unsigned int filter) const;

    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace fur
