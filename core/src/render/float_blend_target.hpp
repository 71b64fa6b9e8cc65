#pragma once
// BlendPrecision::Float: the frame is blended in a half-float target of the
// renderer's own (multisampled like the caller's target), then resolved into
// the caller's framebuffer with ordered dithering (shaders/dither.frag). In
// an 8-bit target every shell's blend rounds to 1/255, so a 256-shell fur's
// faint shells round away; here they accumulate, and only the final value
// is quantised, without bias.

#include "render/gl/gl_handle.hpp"

#include <fur/lighting/tone_mapping.hpp>
#include <fur/render/render_types.hpp>

namespace fur {

class FloatBlendTarget {
public:
    // Makes (or keeps) a target of the viewport's size with the sample count
    // of `target`'s framebuffer and returns it: draw there with the viewport
    // at its origin. With `copyColour` the target's current colour is copied
    // in and the depth cleared (a frame that does not clear blends over what
    // the target held; its depth is not copied). With `decodeCopied` too
    // the copy is decoded from sRGB (a frame in linear light blending over
    // an encoded target), each pixel's samples resolved to one value first.
    RenderTarget begin(const RenderTarget& target, bool copyColour, bool decodeCopied = false);
    // Resolves what was drawn into `target` (samples averaged, times
    // `exposureScale`, through `curve`, encoded to sRGB when `encodeSrgb`,
    // then dithered to 8 bits). Leaves `target` bound for drawing.
    void resolveInto(const RenderTarget& target, double exposureScale = 1.0,
                     ToneMapping curve = ToneMapping::None, bool encodeSrgb = false);

private:
    void allocate(int width, int height, int samples);
    void decodeHeldInto(const RenderTarget& target, GLuint draw);

    int m_width = 0, m_height = 0, m_samples = -1;
    gl::Framebuffer m_drawFbo; // where the frame blends (multisampled when the target is)
    gl::Renderbuffer m_msColour, m_depth;
    gl::Framebuffer m_floatFbo; // single-sample float texture the resolve pass reads
    gl::Texture m_floatColour;
    gl::Program m_dither;
    gl::VertexArray m_empty;
    // A copied colour before it is decoded into the draw target (made when
    // a frame first asks).
    gl::Framebuffer m_heldFbo;
    gl::Texture m_heldColour;
    int m_heldWidth = 0, m_heldHeight = 0;
    gl::Program m_decode;
};

} // namespace fur
