#include "render/passes/shell_pass.hpp"

#include "render/passes/shell_inputs.hpp"

namespace fur {

ShellPass::ShellPass(RendererState& state, const FrameSetup& frame, const gl::ShellFeatures& shells)
    : Pass(state, frame), m_features(shells)
{
    // The probe's reads out, on plain shells only.
    const ShellPassProbe& probe = state.probe;
    gl::ShellFeatures& f = m_features;
    const bool plainShells = !f.shellGroups && !f.prefiltered && !f.lit && !f.strandShape;
    f.probeNoDiffuse = probe.noDiffuseRead && plainShells;
    f.probeNoMask = probe.noMaskRead && plainShells;
    // One read for the diffuse and the mask where they pack (the preset's
    // own diffuse), unless a probe asks for the two. Not for shaped strands:
    // they read the mask again at their own UVs (curl, clumps) and its
    // green, so packing would save no read (and their groups read the
    // diffuse alone). Prefiltered shells read their layer instead.
    f.packedMask = state.packedTexels && !frame.meshColour && !f.prefiltered && !f.strandShape &&
                   !f.probeNoDiffuse && !f.probeNoMask && !probe.unpackedReads;
}

void ShellPass::draw(FrameStats& stats) const
{
    const gl::GpuMesh& mesh = *m_state.mesh;
    const gl::ShellFeatures& f = m_features;
    const ShellPlan& plan = m_frame.plan;
    const ShellFrame& frame = m_frame.frame;
    if (f.shellGroups && plan.instances > 0) {
        m_state.prepareShellColours(frame.authored);
        glBindBufferBase(GL_UNIFORM_BUFFER, gl::kShellColoursBinding, m_state.shellColours.id());
    }
    if (f.packedMask) {
        glActiveTexture(GL_TEXTURE0); // the fins and the base read the diffuse alone
        glBindTexture(GL_TEXTURE_2D, m_state.packedTexture(m_frame.lit));
    }
    if (f.selfShadow)
        m_state.bindCoverageLines();
    const gl::ShellProgram& shell = m_state.programs.get(f);
    glUseProgram(shell.program.id());
    gl::PassBlock pass = passBlock(m_state, m_frame);
    m_state.blocks.bindPass(gl::PassKind::Shells, pass);
    if (f.hiddenShellCull)
        glEnable(GL_CLIP_DISTANCE0);
    const ShellPassProbe& probe = m_state.probe;
    if (m_state.preset.shells.cullBackFaces || probe.cullBackFaces)
        glEnable(GL_CULL_FACE); // glCullFace(GL_BACK) and the winding as for the base
    if (probe.noDepthTest)
        glDisable(GL_DEPTH_TEST);
    if (m_state.countFragments)
        glBeginQuery(GL_SAMPLES_PASSED, m_state.fragmentQuery.id());
    // Every shell trimmed, or no part has fur: nothing to draw.
    if (plan.instances > 0)
        for (const gl::GpuMesh::MaterialRange& run : m_frame.furRuns) {
            m_frame.bindRun(m_state, run);
            if (m_state.separateDraws) {
                for (int i = 0; i < plan.instances; ++i) {
                    pass.firstShell = i;
                    m_state.blocks.bindPass(gl::PassKind::Shells, pass);
                    glDrawElements(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, firstIndex(run));
                    ++stats.drawCalls;
                }
            } else {
                glDrawElementsInstanced(GL_TRIANGLES, run.count, GL_UNSIGNED_INT, firstIndex(run),
                                        plan.instances);
                ++stats.drawCalls;
                ++stats.instancedDrawCalls;
            }
        }
    glDisable(GL_CLIP_DISTANCE0);
    if (m_state.countFragments) {
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint64 samples = 0;
        glGetQueryObjectui64v(m_state.fragmentQuery.id(), GL_QUERY_RESULT, &samples);
        stats.shellFragments = static_cast<long long>(samples);
    }
    stats.triangles +=
        std::size_t(mesh.furIndexCount / 3) * std::size_t(mesh.furIndexCount > 0 ? plan.instances : 0);
    stats.variant = f.describe() + (stats.finDrawCalls > 0 ? "+fins" : "");
}

} // namespace fur
