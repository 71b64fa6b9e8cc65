#include "state_guard.hpp"

namespace fur::gl {

StateGuard::StateGuard()
{
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_drawFramebuffer);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_readFramebuffer);
    glGetIntegerv(GL_RENDERBUFFER_BINDING, &m_renderbuffer);
    glGetBooleanv(GL_COLOR_WRITEMASK, m_colourMask);
    m_stencilTest = glIsEnabled(GL_STENCIL_TEST);
    m_framebufferSrgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    m_polygonOffsetFill = glIsEnabled(GL_POLYGON_OFFSET_FILL);
    m_alphaToCoverage = glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE);
    m_colourLogicOp = glIsEnabled(GL_COLOR_LOGIC_OP);
    m_rasterizerDiscard = glIsEnabled(GL_RASTERIZER_DISCARD);
    glGetIntegerv(GL_POLYGON_MODE, m_polygonMode);
    glGetDoublev(GL_DEPTH_RANGE, m_depthRange);
    // What every draw expects, whatever the host left.
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_RASTERIZER_DISCARD);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDepthRange(0.0, 1.0);
    glGetIntegerv(GL_VIEWPORT, m_viewport);
    m_blend = glIsEnabled(GL_BLEND);
    glGetIntegerv(GL_BLEND_SRC_RGB, &m_blendSrcRgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &m_blendDstRgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &m_blendSrcAlpha);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &m_blendDstAlpha);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &m_blendEquationRgb);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &m_blendEquationAlpha);
    m_depthTest = glIsEnabled(GL_DEPTH_TEST);
    glGetIntegerv(GL_DEPTH_FUNC, &m_depthFunc);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &m_depthMask);
    m_cullFace = glIsEnabled(GL_CULL_FACE);
    glGetIntegerv(GL_CULL_FACE_MODE, &m_cullFaceMode);
    glGetIntegerv(GL_FRONT_FACE, &m_frontFace);
    for (int i = 0; i < kClipDistances; ++i) {
        m_clipDistances[i] = glIsEnabled(GLenum(GL_CLIP_DISTANCE0 + i));
        glDisable(GLenum(GL_CLIP_DISTANCE0 + i));
    }
    m_scissorTest = glIsEnabled(GL_SCISSOR_TEST);
    glGetIntegerv(GL_SCISSOR_BOX, m_scissorBox);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &m_arrayBuffer);
    glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &m_uniformBuffer);
    for (int i = 0; i < kUniformBindings; ++i) {
        glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, GLuint(i), &m_uniformBuffers[i]);
        glGetInteger64i_v(GL_UNIFORM_BUFFER_START, GLuint(i), &m_uniformBufferStarts[i]);
        glGetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, GLuint(i), &m_uniformBufferSizes[i]);
    }
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &m_unpackAlignment);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &m_unpackRowLength);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &m_unpackSkipRows);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &m_unpackSkipPixels);
    glGetIntegerv(GL_PACK_ALIGNMENT, &m_packAlignment);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &m_packRowLength);
    glGetIntegerv(GL_PACK_SKIP_ROWS, &m_packSkipRows);
    glGetIntegerv(GL_PACK_SKIP_PIXELS, &m_packSkipPixels);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &m_pixelPackBuffer);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &m_pixelUnpackBuffer);
    // Texels go to and from client memory, rows as the renderer packs them.
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, m_clearColour);
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, &m_clearDepth);
    glGetIntegerv(GL_CURRENT_PROGRAM, &m_program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &m_vertexArray);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &m_activeTexture);
    for (int i = 0; i < kTextureUnits; ++i) {
        glActiveTexture(GLenum(GL_TEXTURE0 + i));
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &m_textures[i]);
        glGetIntegerv(GL_SAMPLER_BINDING, &m_samplers[i]);
    }
    for (int i = 0; i < kBufferTextureUnits; ++i) {
        glActiveTexture(GLenum(GL_TEXTURE0 + kBufferTextureFirst + i));
        glGetIntegerv(GL_TEXTURE_BINDING_BUFFER, &m_bufferTextures[i]);
    }
    glActiveTexture(GLenum(GL_TEXTURE0 + kArrayTextureUnit));
    glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &m_arrayTexture);
    glGetIntegerv(GL_SAMPLER_BINDING, &m_arraySampler);
    glGetIntegerv(GL_TEXTURE_BUFFER_BINDING, &m_textureBuffer);
    glActiveTexture(GLenum(m_activeTexture));
}

namespace {

void setEnabled(GLenum cap, GLboolean on)
{
    if (on)
        glEnable(cap);
    else
        glDisable(cap);
}

} // namespace

StateGuard::~StateGuard()
{
    for (int i = 0; i < kTextureUnits; ++i) {
        glActiveTexture(GLenum(GL_TEXTURE0 + i));
        glBindTexture(GL_TEXTURE_2D, GLuint(m_textures[i]));
        glBindSampler(GLuint(i), GLuint(m_samplers[i]));
    }
    for (int i = 0; i < kBufferTextureUnits; ++i) {
        glActiveTexture(GLenum(GL_TEXTURE0 + kBufferTextureFirst + i));
        glBindTexture(GL_TEXTURE_BUFFER, GLuint(m_bufferTextures[i]));
    }
    glActiveTexture(GLenum(GL_TEXTURE0 + kArrayTextureUnit));
    glBindTexture(GL_TEXTURE_2D_ARRAY, GLuint(m_arrayTexture));
    glBindSampler(GLuint(kArrayTextureUnit), GLuint(m_arraySampler));
    glBindBuffer(GL_TEXTURE_BUFFER, GLuint(m_textureBuffer));
    glActiveTexture(GLenum(m_activeTexture));
    glBindVertexArray(GLuint(m_vertexArray));
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(m_arrayBuffer));
    // Size 0 means the whole buffer was bound (glBindBufferBase).
    for (int i = 0; i < kUniformBindings; ++i) {
        if (m_uniformBuffers[i] != 0 && m_uniformBufferSizes[i] > 0)
            glBindBufferRange(GL_UNIFORM_BUFFER, GLuint(i), GLuint(m_uniformBuffers[i]),
                              GLintptr(m_uniformBufferStarts[i]), GLsizeiptr(m_uniformBufferSizes[i]));
        else
            glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(i), GLuint(m_uniformBuffers[i]));
    }
    glBindBuffer(GL_UNIFORM_BUFFER, GLuint(m_uniformBuffer));
    glUseProgram(GLuint(m_program));
    glClearDepth(m_clearDepth);
    glClearColor(m_clearColour[0], m_clearColour[1], m_clearColour[2], m_clearColour[3]);
    setEnabled(GL_SCISSOR_TEST, m_scissorTest);
    for (int i = 0; i < kClipDistances; ++i)
        setEnabled(GLenum(GL_CLIP_DISTANCE0 + i), m_clipDistances[i]);
    glScissor(m_scissorBox[0], m_scissorBox[1], m_scissorBox[2], m_scissorBox[3]);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, m_unpackRowLength);
    glPixelStorei(GL_UNPACK_ALIGNMENT, m_unpackAlignment);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, m_unpackSkipRows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, m_unpackSkipPixels);
    glPixelStorei(GL_PACK_ALIGNMENT, m_packAlignment);
    glPixelStorei(GL_PACK_ROW_LENGTH, m_packRowLength);
    glPixelStorei(GL_PACK_SKIP_ROWS, m_packSkipRows);
    glPixelStorei(GL_PACK_SKIP_PIXELS, m_packSkipPixels);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(m_pixelPackBuffer));
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, GLuint(m_pixelUnpackBuffer));
    glFrontFace(GLenum(m_frontFace));
    glCullFace(GLenum(m_cullFaceMode));
    setEnabled(GL_CULL_FACE, m_cullFace);
    glDepthMask(m_depthMask);
    glDepthFunc(GLenum(m_depthFunc));
    setEnabled(GL_DEPTH_TEST, m_depthTest);
    glBlendEquationSeparate(GLenum(m_blendEquationRgb), GLenum(m_blendEquationAlpha));
    glBlendFuncSeparate(GLenum(m_blendSrcRgb), GLenum(m_blendDstRgb), GLenum(m_blendSrcAlpha),
                        GLenum(m_blendDstAlpha));
    setEnabled(GL_BLEND, m_blend);
    glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
    glDepthRange(m_depthRange[0], m_depthRange[1]);
    // Core profile: one mode for both faces (GL_POLYGON_MODE reports it twice).
    glPolygonMode(GL_FRONT_AND_BACK, GLenum(m_polygonMode[0]));
    setEnabled(GL_RASTERIZER_DISCARD, m_rasterizerDiscard);
    setEnabled(GL_COLOR_LOGIC_OP, m_colourLogicOp);
    setEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE, m_alphaToCoverage);
    setEnabled(GL_POLYGON_OFFSET_FILL, m_polygonOffsetFill);
    setEnabled(GL_FRAMEBUFFER_SRGB, m_framebufferSrgb);
    setEnabled(GL_STENCIL_TEST, m_stencilTest);
    glColorMask(m_colourMask[0], m_colourMask[1], m_colourMask[2], m_colourMask[3]);
    glBindRenderbuffer(GL_RENDERBUFFER, GLuint(m_renderbuffer));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(m_readFramebuffer));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(m_drawFramebuffer));
}

} // namespace fur::gl
