#include "render/passes/fin_pass.hpp"

#include "render/passes/shell_inputs.hpp"

namespace fur {

FinPass::FinPass(RendererState& state, const FrameSetup& frame, const gl::ShellFeatures& shells)
    : Pass(state, frame), m_features(shells)
{
    m_features.fins = true;
    m_features.opacityCorrection = false;
    m_features.shellGroups = false;
    m_features.prefiltered = false;
    m_features.stackedLayers = 0;
    m_features.packedMask = false;      // unit 0 holds the diffuse alone here
    m_features.hiddenShellCull = false; // a fin stands on an edge: seen from the side
    // A fin's UV changes only along its edge, so its derivatives cannot take
    // a light's path into the UV: fins are lit unshadowed (docs/shading.md).
    m_features.selfShadow = false;
}

bool FinPass::wanted() const
{
    return m_state.preset.fins.on() && !m_frame.furRuns.empty();
}

void FinPass::draw(FrameStats& stats) const
{
    const gl::GpuMesh& mesh = *m_state.mesh;
    if (!m_state.fins) {
        m_state.fins = gl::GpuFins::upload(mesh);
        ++m_state.uploads.finMeshes;
    }
    gl::GpuFins& fins = *m_state.fins;
    if (fins.arrange(mesh))
        ++m_state.uploads.finArrangements;
    glBindVertexArray(fins.doubled.vertexArray.id());
    const gl::ShellProgram& program = m_state.programs.get(m_features);
    glUseProgram(program.program.id());
    gl::PassBlock pass = passBlock(m_state, m_frame);
    pass.finTipFirst = fins.tipFirst;
    m_state.blocks.bindPass(gl::PassKind::Fins, pass);
    glDepthMask(GL_FALSE);
    std::vector<gl::GpuMesh::MaterialRange> runs;
    if (m_frame.meshColour)
        runs = fins.ranges;
    else
        runs.push_back({0, fins.indexCount, -1});
    for (const gl::GpuMesh::MaterialRange& run : runs) {
        if (run.count == 0)
            continue;
        m_frame.bindRun(m_state, run);
        glDrawElements(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, firstIndex(run));
        ++stats.drawCalls;
        ++stats.finDrawCalls;
        stats.triangles += std::size_t(run.count / 3);
    }
    glDepthMask(GL_TRUE);
    glBindVertexArray(mesh.vertexArray.id());
}

} // namespace fur
