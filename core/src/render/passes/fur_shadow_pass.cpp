#include "render/passes/fur_shadow_pass.hpp"

#include "render/gl/framebuffer_status.hpp"
#include "render/passes/shell_inputs.hpp"

namespace fur {

namespace {

// One 2D array of `count` layers of size x size on `unit`, filtered by
// `filter`, reading `border` outside the map.
gl::Texture layeredTexture(GLuint unit, GLenum internalFormat, GLenum format, GLenum type, int size,
                           int count, GLint filter, float border)
{
    gl::Texture t = gl::createTexture();
    glActiveTexture(GL_TEXTURE0 + unit); // the unit it is read on: no other unit's binding moves
    glBindTexture(GL_TEXTURE_2D_ARRAY, t.id());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GLint(internalFormat), size, size, count, 0, format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float colour[4] = {border, border, border, border};
    glTexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, colour);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    return t;
}

// The outermost shell's depth (read as a value, nearest: a depth between a
// shell's and the empty map's far 1 is neither) and the opacity layers
// (half float, filtered, half its side: furOpacitySize), one framebuffer
// each per layer.
void allocateFurShadowMaps(RendererState::FurShadowMaps& maps, int size, int count)
{
    maps.nearestLayers.clear();
    maps.opacityLayers.clear();
    maps.nearest = layeredTexture(gl::kFurNearestUnit, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT,
                                  size, count, GL_NEAREST, 1.0f);
    maps.opacity = layeredTexture(gl::kFurOpacityUnit, GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT,
                                  furOpacitySize(size), count, GL_LINEAR, 0.0f);
    for (int layer = 0; layer < count; ++layer) {
        gl::Framebuffer depth = gl::createFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, depth.id());
        glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, maps.nearest.id(), 0, layer);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        gl::checkFramebufferComplete("renderer", "fur shadow depth " + std::to_string(layer));
        maps.nearestLayers.push_back(std::move(depth));
        gl::Framebuffer opacity = gl::createFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, opacity.id());
        glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, maps.opacity.id(), 0, layer);
        glDrawBuffer(GL_COLOR_ATTACHMENT0);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        gl::checkFramebufferComplete("renderer", "fur shadow opacity " + std::to_string(layer));
        maps.opacityLayers.push_back(std::move(opacity));
    }
    maps.size = size;
    maps.count = count;
}

} // namespace

gl::ShellFeatures furCasterFeatures(const RendererState& state, const FrameSetup& frame, int caster)
{
    const gl::ShellFeatures drawn = shellFeatures(state, frame);
    gl::ShellFeatures f;
    f.shells = true;
    f.wind = drawn.wind;
    f.lengthVertex = drawn.lengthVertex;
    f.lengthTexture = drawn.lengthTexture;
    f.lengthMeshUv = drawn.lengthMeshUv;
    f.motion = drawn.motion;
    f.groom = drawn.groom;
    f.strandShape = drawn.strandShape;
    f.skin = drawn.skin;
    f.morph = drawn.morph;
    f.tileBySize = drawn.tileBySize;
    f.triplanar = drawn.triplanar;
    f.furCaster = caster;
    return f;
}

void FurShadowPass::draw(FrameStats& stats) const
{
    const FrameShadows& shadows = m_frame.shadows;
    if (shadows.maps == 0)
        return;
    RendererState::FurShadowMaps& maps = m_state.furShadowMaps;
    if (maps.size != shadows.furSize || maps.count < shadows.maps) {
        allocateFurShadowMaps(maps, shadows.furSize, shadows.maps);
        ++m_state.uploads.furShadowMaps;
    }
    // As the body's maps: the host's scissor off, casters nearer the light
    // than the fitted depth clamped, both sides of every shell.
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    const GLboolean clamp = glIsEnabled(GL_DEPTH_CLAMP);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_CLAMP);
    const gl::ShellProgram& depthProgram = m_state.programs.get(furCasterFeatures(m_state, m_frame, 1));
    const gl::ShellProgram& coverageProgram = m_state.programs.get(furCasterFeatures(m_state, m_frame, 2));
    gl::PassBlock pass = passBlock(m_state, m_frame);
    const int instances = furCasterShells(m_frame.plan.instances);
    const auto drawShells = [&](int count) {
        if (instances > 0)
            for (const gl::GpuMesh::MaterialRange& run : m_frame.furRuns) {
                glDrawElementsInstanced(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, firstIndex(run), count);
                ++stats.drawCalls;
                ++stats.instancedDrawCalls;
            }
    };
    for (int light = 0; light < kMaxStageLights; ++light) {
        const int layer = shadows.lights[std::size_t(light)].layer;
        if (layer < 0)
            continue;
        pass.shadowLight = light;
        // The body's pass wrote this light's block with the same contents.
        m_state.blocks.bindPass(gl::PassKind(int(gl::PassKind::Shadow0) + light), pass);
        // Where the fur begins along each ray: the nearest shell's depth
        // (every one: on an open mesh, or at a hard edge whose shells part,
        // an inner shell can be the first a ray meets).
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, maps.nearestLayers[std::size_t(layer)].id());
        glViewport(0, 0, shadows.furSize, shadows.furSize);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDisable(GL_BLEND);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glUseProgram(depthProgram.program.id());
        if (!m_state.probe.noFurShadowStart)
            drawShells(instances);
        // Every shell's coverage summed into the layers behind it, read
        // against that depth (bound on its unit, not this target's), at
        // half its side: each coverage texel spans 2 x 2 of the depth's.
        glActiveTexture(GL_TEXTURE0 + gl::kFurNearestUnit);
        glBindTexture(GL_TEXTURE_2D_ARRAY, maps.nearest.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, maps.opacityLayers[std::size_t(layer)].id());
        glViewport(0, 0, furOpacitySize(shadows.furSize), furOpacitySize(shadows.furSize));
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);
        glUseProgram(coverageProgram.program.id());
        if (!m_state.probe.noFurShadowCoverage)
            drawShells(instances);
        ++stats.furShadowMapDraws;
    }
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    if (!clamp)
        glDisable(GL_DEPTH_CLAMP);
    if (scissor)
        glEnable(GL_SCISSOR_TEST);
    glActiveTexture(GL_TEXTURE0 + gl::kFurNearestUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, maps.nearest.id());
    glActiveTexture(GL_TEXTURE0 + gl::kFurOpacityUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, maps.opacity.id());
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_frame.target.framebuffer);
    glViewport(m_frame.target.x, m_frame.target.y, m_frame.target.width, m_frame.target.height);
}

} // namespace fur
