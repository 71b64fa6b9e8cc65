#include "render/passes/base_pass.hpp"

#include <algorithm>

namespace fur {

gl::ShellFeatures baseFeatures(const RendererState& state, const FrameSetup& frame)
{
    gl::ShellFeatures f;
    f.checkNonFinite = state.checks.flagNonFinite;
    f.injectNaN = state.checks.injectNaN;
    f.meshColour = frame.meshColour;
    f.tileBySize = state.preset.textures.tilesByIsland();
    f.triplanar = state.preset.textures.triplanar();
    f.lit = frame.lit;
    f.graded = frame.graded;
    f.lights = frame.lights;
    f.shadowMap = frame.shadows.casting;
    f.skin = frame.skin;
    f.morph = frame.morph;
    return f;
}

void BasePass::draw(FrameStats& stats) const
{
    const gl::ShellProgram& base = m_state.programs.get(baseFeatures(m_state, m_frame));
    glUseProgram(base.program.id());
    m_state.blocks.bindPass(gl::PassKind::Base, passBlock(m_state, m_frame));
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(m_frame.mirrored ? GL_CW : GL_CCW);
    for (const gl::GpuMesh::MaterialRange& run : m_frame.furRuns) {
        m_frame.bindRun(m_state, run);
        glDrawElements(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, firstIndex(run));
        ++stats.drawCalls;
    }
    stats.triangles = m_state.mesh->arrangedIndices.size() / 3; // the furred and bare parts, not hidden ones
}

void BarePartsPass::draw(FrameStats& stats) const
{
    // Lambert and ambient under the stage whatever the fur's shading; the
    // root's occlusion is the fur's, not theirs.
    gl::ShellFeatures features = baseFeatures(m_state, m_frame);
    features.lit = true;
    features.bare = true;
    features.tileBySize = false; // its colour is at the mesh's UV; nothing of it is tiled
    features.triplanar = false;
    features.meshColour = true; // its material's colour in uDiffuse
    features.lights = std::min(int(m_frame.params.stage.lights.size()), kMaxStageLights);
    const gl::ShellProgram& program = m_state.programs.get(features);
    glUseProgram(program.program.id());
    gl::PassBlock pass = passBlock(m_state, m_frame);
    pass.occlusion = 0.0f;
    m_state.blocks.bindPass(gl::PassKind::Bare, pass);
    for (const gl::GpuMesh::MaterialRange& range : m_state.mesh->bareRanges) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, m_state.materialColour(range.material, m_frame.lit));
        glDrawElements(GL_TRIANGLES, range.count, GL_UNSIGNED_INT, firstIndex(range));
        ++stats.drawCalls;
    }
    if (!m_frame.meshColour) { // the shells read the preset's diffuse again
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, m_state.diffuseTexture(m_frame.lit));
    }
}

} // namespace fur
