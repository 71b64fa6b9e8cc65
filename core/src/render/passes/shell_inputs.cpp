#include "render/passes/shell_inputs.hpp"

#include "render/passes/base_pass.hpp"

namespace fur {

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
    features.groom = state.combsWithMap() || preset.groom.hangs();
    features.strandShape = preset.strand.shaped();
    features.hiddenShellCull = frame.clipHidden;
    // Terms switched off (strength 0) and absent lights compile away.
    const ShadingSettings& shading = preset.shading;
    const bool lights = frame.lit && features.lights > 0;
    features.lobes = lights && (shading.primary.strength > 0.0 || shading.secondary.strength > 0.0);
    features.rim = lights && shading.rimStrength > 0.0;
    features.maskStrand = features.lobes && shading.secondaryMask == SpecularMask::Strand;
    features.maskNoise = features.lobes && shading.secondaryMask == SpecularMask::Noise;
    features.selfShadow = lights && shading.selfShadowed();
    return features;
}

void beginShellBlending()
{
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

} // namespace fur
