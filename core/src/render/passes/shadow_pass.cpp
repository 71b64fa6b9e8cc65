#include "render/passes/shadow_pass.hpp"

#include "render/gl/framebuffer_status.hpp"

namespace fur {

namespace {

// A depth-only array of `count` layers of size x size, compared in hardware
// (a read at or nearer than the stored depth is lit), filtered 2x2, lit
// outside the map; one framebuffer a layer.
void allocateShadowMaps(RendererState::ShadowMaps& maps, int size, int count)
{
    maps.layers.clear();
    maps.depth = gl::createTexture();
    glActiveTexture(GL_TEXTURE0 +
                    gl::kShadowMapUnit); // the unit it is read on: no other unit's binding moves
    glBindTexture(GL_TEXTURE_2D_ARRAY, maps.depth.id());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, size, size, count, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float far[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, far);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    for (int layer = 0; layer < count; ++layer) {
        gl::Framebuffer fbo = gl::createFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
        glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, maps.depth.id(), 0, layer);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        gl::checkFramebufferComplete("renderer", "shadow map " + std::to_string(layer));
        maps.layers.push_back(std::move(fbo));
    }
    maps.size = size;
    maps.count = count;
}

} // namespace

void ShadowPass::draw(FrameStats& stats) const
{
    const FrameShadows& shadows = m_frame.shadows;
    m_state.lastShadows = shadows;
    if (shadows.maps == 0)
        return;
    RendererState::ShadowMaps& maps = m_state.shadowMaps;
    if (maps.size != shadows.size || maps.count < shadows.maps) {
        allocateShadowMaps(maps, shadows.size, shadows.maps);
        ++m_state.uploads.shadowMaps;
    }
    gl::ShellFeatures caster;
    caster.shadowCaster = true;
    caster.skin = m_frame.skin;
    caster.morph = m_frame.morph;
    const gl::ShellProgram& program = m_state.programs.get(caster);
    glUseProgram(program.program.id());
    // Every shown triangle casts, from either side (a ground is one-sided);
    // casters nearer the light than the fitted depth are clamped, not cut.
    // The host's scissor (a frame that does not clear keeps it) would cut
    // the maps; its depth clamp is its own.
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    const GLboolean clamp = glIsEnabled(GL_DEPTH_CLAMP);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_CLAMP);
    glViewport(0, 0, shadows.size, shadows.size);
    gl::PassBlock pass = passBlock(m_state, m_frame);
    const auto indices = GLsizei(m_state.mesh->arrangedIndices.size());
    for (int light = 0; light < kMaxStageLights; ++light) {
        const int layer = shadows.lights[std::size_t(light)].layer;
        if (layer < 0)
            continue;
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, maps.layers[std::size_t(layer)].id());
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        pass.shadowLight = light;
        // A buffer a light: no buffer is rewritten between this frame's draws.
        m_state.blocks.bindPass(gl::PassKind(int(gl::PassKind::Shadow0) + light), pass);
        glDrawElements(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr);
        ++stats.drawCalls;
        ++stats.shadowMapDraws;
    }
    if (!clamp)
        glDisable(GL_DEPTH_CLAMP);
    if (scissor)
        glEnable(GL_SCISSOR_TEST);
    glActiveTexture(GL_TEXTURE0 + gl::kShadowMapUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, maps.depth.id());
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_frame.target.framebuffer);
    glViewport(m_frame.target.x, m_frame.target.y, m_frame.target.width, m_frame.target.height);
}

} // namespace fur
