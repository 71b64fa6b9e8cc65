#pragma once
// The renderer's contract with its host (docs/architecture.md, "The
// renderer's GL contract"): the renderer draws into the framebuffer it is
// handed whatever state the host left, and leaves the host's state as it
// was. StateGuard saves every piece of state the renderer changes and
// restores it on scope exit; on entry it also sets the state every draw
// expects and the host may have changed: all colour channels written,
// stencil, sRGB writes, polygon offset, alpha-to-coverage, logic ops and
// rasterizer discard off, polygons filled, depth range [0, 1], pixel
// transfers to and from client memory with no skipped rows or pixels, and every
// clip plane off (no program of the renderer writes gl_ClipDistance but the
// hidden shells' clip, fur/render/hidden_shells.hpp, which enables plane 0
// around its draw).

#include <epoxy/gl.h>

namespace fur::gl {

class StateGuard {
public:
    StateGuard();
    ~StateGuard();
    StateGuard(const StateGuard&) = delete;
    StateGuard& operator=(const StateGuard&) = delete;

    static constexpr int kTextureUnits = 4;     // diffuse, alpha, length, direction
    static constexpr int kArrayTextureUnit = 7; // the prefiltered shells' layers (kPrefilteredUnit)

private:
    GLint m_drawFramebuffer = 0;
    GLint m_readFramebuffer = 0; // binding GL_FRAMEBUFFER (the float and offscreen targets) sets it too
    GLint m_renderbuffer = 0;
    GLboolean m_colourMask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
    GLboolean m_stencilTest = GL_FALSE;
    GLboolean m_framebufferSrgb = GL_FALSE;
    GLboolean m_polygonOffsetFill = GL_FALSE;
    GLboolean m_alphaToCoverage = GL_FALSE;
    GLboolean m_colourLogicOp = GL_FALSE;
    GLboolean m_rasterizerDiscard = GL_FALSE;
    GLint m_polygonMode[2] = {GL_FILL, GL_FILL};
    GLdouble m_depthRange[2] = {0.0, 1.0};
    GLint m_viewport[4] = {};
    GLboolean m_blend = GL_FALSE;
    GLint m_blendSrcRgb = 0, m_blendDstRgb = 0, m_blendSrcAlpha = 0, m_blendDstAlpha = 0;
    GLint m_blendEquationRgb = 0, m_blendEquationAlpha = 0;
    GLboolean m_depthTest = GL_FALSE;
    GLint m_depthFunc = 0;
    GLboolean m_depthMask = GL_TRUE;
    GLboolean m_cullFace = GL_FALSE;
    GLint m_cullFaceMode = 0;
    GLint m_frontFace = 0;
    static constexpr int kClipDistances = 8; // GL_MAX_CLIP_DISTANCES is at least 8
    GLboolean m_clipDistances[kClipDistances] = {};
    GLboolean m_scissorTest = GL_FALSE;
    GLint m_scissorBox[4] = {};
    GLint m_arrayBuffer = 0;
    // Uniform block bindings 0-3 (kShellColoursBinding, the shell colours,
    // and the frame, material and pass blocks, gl/uniform_blocks.hpp) and
    // the generic uniform buffer binding.
    static constexpr int kUniformBindings = 4;
    GLint m_uniformBuffer = 0;
    GLint m_uniformBuffers[kUniformBindings] = {};
    GLint64 m_uniformBufferStarts[kUniformBindings] = {};
    GLint64 m_uniformBufferSizes[kUniformBindings] = {};
    GLint m_unpackAlignment = 4;
    GLint m_unpackRowLength = 0;
    // Reading texels back (the sRGB copies, gl/gpu_texture.hpp): the pack
    // state and both pixel buffer bindings, set to tight rows from client
    // memory on entry.
    GLint m_packAlignment = 4, m_packRowLength = 0, m_packSkipRows = 0, m_packSkipPixels = 0;
    GLint m_unpackSkipRows = 0, m_unpackSkipPixels = 0;
    GLint m_pixelPackBuffer = 0, m_pixelUnpackBuffer = 0;
    GLfloat m_clearColour[4] = {};
    GLfloat m_clearDepth = 1.0f;
    GLint m_program = 0;
    GLint m_vertexArray = 0;
    GLint m_activeTexture = 0;
    GLint m_textures[kTextureUnits] = {};
    GLint m_samplers[kTextureUnits] = {};
    // Units 4-6: the deformation's buffer textures (shell_programs.hpp), and
    // the buffer-texture buffer binding the pose upload uses.
    static constexpr int kBufferTextureFirst = 4, kBufferTextureUnits = 3;
    GLint m_bufferTextures[kBufferTextureUnits] = {};
    GLint m_textureBuffer = 0;
    // Unit 7 (kArrayTextureUnit): the prefiltered shells' 2D array and its sampler.
    GLint m_arrayTexture = 0;
    GLint m_arraySampler = 0;
};

} // namespace fur::gl
