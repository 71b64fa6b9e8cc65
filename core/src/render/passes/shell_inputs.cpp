#include "render/passes/shell_inputs.hpp"

#include "render/passes/base_pass.hpp"

#include <cmath>
#include <numbers>

namespace fur {

namespace {

// Combing needs a direction map to comb by.
bool combs(const RendererState& state)
{
    return state.preset.groom.combs() && state.uploadedSizes[kDirectionSlot].width > 0;
}

} // namespace

gl::ShellFeatures shellFeatures(const RendererState& state, const FrameSetup& frame)
{
    const Preset& preset = state.preset;
    gl::ShellFeatures features = baseFeatures(state, frame);
    features.shells = true;
    features.wind = frame.frame.wind && !state.probe.noVertexWind;
    features.lengthVertex = preset.length.source == LengthSource::Vertex && state.mesh->hasLengthFactors;
    features.lengthTexture = preset.length.source == LengthSource::Texture && state.textureMax.hasLengthMap;
    features.lengthMeshUv = features.lengthTexture && preset.length.mapSpace == LengthMapSpace::Mesh;
    features.opacityCorrection = frame.frame.powerCorrected();
    features.shellGroups = frame.frame.grouped && !frame.prefiltered;
    features.prefiltered = frame.prefiltered;
    features.stackedLayers = frame.stacked ? frame.frame.drawn : 0;
    features.motion = frame.motion;
    // Grooming: gravity, or the direction map's bend where there is a map.
    features.groom = combs(state) || preset.groom.hangs();
    features.strandShape = preset.strand.shaped();
    features.hiddenShellCull = frame.clipHidden;
    // Terms switched off (strength 0) and absent lights compile away.
    const ShadingSettings& shading = preset.shading;
    const bool lights = frame.lit && features.lights > 0;
    features.lobes = lights && (shading.primary.strength > 0.0 || shading.secondary.strength > 0.0);
    features.rim = lights && shading.rimStrength > 0.0;
    features.maskStrand = features.lobes && shading.secondaryMask == SpecularMask::Strand;
    features.maskNoise = features.lobes && shading.secondaryMask == SpecularMask::Noise;
    return features;
}

void useShellProgram(const gl::ShellProgram& shell, const gl::ShellFeatures& features,
                     const RendererState& state, const FrameSetup& frame)
{
    const Preset& preset = state.preset;
    const ShellFrame& f = frame.frame;
    glUseProgram(shell.program.id());
    setCommonUniforms(shell, frame.mvp, preset);
    glUniform1f(shell.meshToFur, float(1.0 / frame.params.furScale));
    if (frame.lighting)
        setLightingUniforms(shell, *frame.lighting, preset.shading);
    glUniform1f(shell.shellSpacing, float(f.spacing));
    glUniform1f(shell.shellCount, float(f.layerDivisor));
    glUniform1i(shell.firstShell, 0);
    glUniform1f(shell.lengthScale, float(preset.length.scale));
    if (features.wind) {
        glUniform1f(shell.phase, float(f.phase));
        glUniform1f(shell.waveScale, float(f.waveScaleNow));
        glUniform1f(shell.stiffness, float(preset.wind.stiffness));
        glUniform3f(shell.bend, float(f.bend.x), float(f.bend.y), float(f.bend.z));
    }
    if (features.motion) {
        glUniform1f(shell.stiffness, float(preset.wind.stiffness));
        glUniform1f(shell.motionScale, float(-preset.motion.strength / kMotionSampleSeconds));
        glUniform1f(shell.motionMaxBend, float(preset.motion.maxBend));
        glUniform1i(shell.paletteSize, GLint(state.mesh->paletteSize));
        glUniform1i(shell.morphWeightCount, GLint(state.mesh->morphWeightCount));
    }
    if (features.strandShape) {
        const StrandSettings& s = preset.strand;
        glUniform1f(shell.strandDensity, float(s.density));
        glUniform2f(shell.taper, float(s.rootThickness), float(s.tipThickness));
        glUniform1f(shell.lengthVariation, float(s.lengthVariation));
        glUniform2f(shell.curl, float(s.curlRadius), float(s.curlTurns));
        glUniform1f(shell.clumping, float(s.clumping));
        glUniform1f(shell.clumps, float(s.clumps));
    }
    if (features.groom) {
        const GroomSettings& groom = preset.groom;
        glUniform1f(shell.stiffness, float(preset.wind.stiffness));
        glUniform1f(shell.groomAngle, float(combs(state) ? groom.strength * std::numbers::pi / 2.0 : 0.0));
        glUniform1f(shell.groomProfile, float(groom.profile));
        // Gravity is a world direction (the mesh's down by default), taken
        // into the mesh's space through the model matrix: fur hangs down as
        // the model turns.
        const glm::dvec3 world = groom.gravityDirection == glm::dvec3(0.0)
                                     ? -state.mesh->up
                                     : glm::normalize(groom.gravityDirection);
        const glm::dmat3 linear(frame.model);
        const glm::dvec3 local = std::abs(glm::determinant(linear)) > 1e-300
                                     ? glm::normalize(glm::inverse(linear) * world)
                                     : world;
        glUniform3f(shell.gravity, float(local.x), float(local.y), float(local.z));
        glUniform1f(shell.gravityStrength, float(groom.gravity));
    }
}

void beginShellBlending()
{
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

} // namespace fur
