#include "shell_programs.hpp"

#include "shader_program.hpp"

#include <vector>

namespace fur::gl {

std::uint64_t ShellFeatures::key() const
{
    const unsigned flags =
        unsigned(shells) | unsigned(wind) << 1 | unsigned(lengthVertex) << 2 | unsigned(lengthTexture) << 3 |
        unsigned(opacityCorrection) << 4 | unsigned(shellGroups) << 5 | unsigned(lit) << 6 |
        unsigned(maskStrand) << 7 | unsigned(maskNoise) << 8 | unsigned(lights) << 9 | unsigned(lobes) << 12 |
        unsigned(rim) << 13 | unsigned(skin) << 14 | unsigned(morph) << 15 | unsigned(bare) << 16 |
        unsigned(motion) << 17 | unsigned(meshColour) << 18 | unsigned(groom) << 19 |
        unsigned(lengthMeshUv) << 20 | unsigned(strandShape) << 21 | unsigned(fins) << 22 |
        unsigned(probeNoDiffuse) << 23 | unsigned(probeNoMask) << 24 | unsigned(prefiltered) << 25 |
        unsigned(packedMask) << 26 | unsigned(hiddenShellCull) << 27;
    // M < N <= limits::kMaxLayers (256): 8 bits.
    return std::uint64_t(flags) | std::uint64_t(stackedLayers) << 28;
}

std::string ShellFeatures::describe() const
{
    std::string s = shells ? "shells" : "base";
    if (wind)
        s += "+wind";
    if (lengthVertex)
        s += "+vertex-length";
    if (lengthTexture)
        s += lengthMeshUv ? "+length-map(mesh-uv)" : "+length-map";
    if (opacityCorrection)
        s += "+correction";
    if (shellGroups)
        s += "+groups";
    if (prefiltered)
        s += stackedLayers > 0 ? "+prefiltered-stack" + std::to_string(stackedLayers) : "+prefiltered";
    if (lit)
        s += "+lit" + std::to_string(lights);
    if (lobes)
        s += "+lobes";
    if (rim)
        s += "+rim";
    if (maskStrand)
        s += "+strand-mask";
    if (maskNoise)
        s += "+noise-mask";
    if (skin)
        s += "+skin";
    if (morph)
        s += "+morph";
    if (bare)
        s += "+bare";
    if (motion)
        s += "+motion";
    if (meshColour)
        s += "+mesh-colour";
    if (groom)
        s += "+groom";
    if (strandShape)
        s += "+strand-shape";
    if (fins)
        s += "+fins";
    if (probeNoDiffuse)
        s += "+probe-no-diffuse";
    if (probeNoMask)
        s += "+probe-no-mask";
    if (packedMask)
        s += "+packed";
    if (hiddenShellCull)
        s += "+hidden-cull";
    return s;
}

const ShellProgram& ShellPrograms::get(const ShellFeatures& f)
{
    const auto found = m_programs.find(f.key());
    if (found != m_programs.end())
        return found->second;

    std::vector<std::string> defines;
    if (f.shells)
        defines.push_back("FUR_SHELLS");
    if (f.wind)
        defines.push_back("FUR_WIND");
    if (f.lengthVertex)
        defines.push_back("FUR_LENGTH_VERTEX");
    if (f.lengthTexture)
        defines.push_back("FUR_LENGTH_TEXTURE");
    if (f.lengthTexture && f.lengthMeshUv)
        defines.push_back("FUR_LENGTH_MESH_UV");
    if (f.opacityCorrection)
        defines.push_back("FUR_OPACITY_CORRECTION");
    if (f.shellGroups)
        defines.push_back("FUR_SHELL_GROUPS");
    if (f.prefiltered)
        defines.push_back("FUR_PREFILTERED");
    if (f.prefiltered && f.stackedLayers > 0)
        defines.push_back("FUR_PREFILTERED_STACK " + std::to_string(f.stackedLayers));
    if (f.lit) {
        defines.push_back("FUR_LIT");
        defines.push_back("FUR_LIGHTS " + std::to_string(f.lights));
    }
    if (f.lobes)
        defines.push_back("FUR_LOBES");
    if (f.rim)
        defines.push_back("FUR_RIM");
    if (f.maskStrand)
        defines.push_back("FUR_MASK_STRAND");
    if (f.maskNoise)
        defines.push_back("FUR_MASK_NOISE");
    if (f.skin)
        defines.push_back("FUR_SKIN");
    if (f.morph)
        defines.push_back("FUR_MORPH");
    if (f.bare)
        defines.push_back("FUR_BARE");
    if (f.motion)
        defines.push_back("FUR_MOTION");
    if (f.groom)
        defines.push_back("FUR_GROOM");
    if (f.strandShape)
        defines.push_back("FUR_STRAND_SHAPE");
    if (f.fins)
        defines.push_back("FUR_FINS");
    if (f.probeNoDiffuse)
        defines.push_back("FUR_PROBE_NO_DIFFUSE");
    if (f.probeNoMask)
        defines.push_back("FUR_PROBE_NO_MASK");
    if (f.packedMask)
        defines.push_back("FUR_PACKED_MASK");
    if (f.hiddenShellCull)
        defines.push_back("FUR_HIDDEN_SHELL_CULL");
    if (f.meshColour || f.bare)
        defines.push_back("FUR_MESH_COLOUR");

    ShellProgram p;
    p.program = buildProgram("fur shader [" + f.describe() + "]", embeddedShaderSource("fur.vert"),
                             embeddedShaderSource("fur.frag"), defines);
    const GLuint id = p.program.id();
    const auto loc = [id](const char* name) { return glGetUniformLocation(id, name); };
    p.modelViewProjection = loc("uModelViewProjection");
    p.uvScale = loc("uUvScale");
    p.uvOffset = loc("uUvOffset");
    p.meshToFur = loc("uMeshToFur");
    p.meshUvScale = loc("uMeshUvScale");
    p.meshUvOffset = loc("uMeshUvOffset");
    p.rampCount = loc("uRampCount");
    p.rampMode = loc("uRampMode");
    p.rampPosition = loc("uRampPosition");
    p.rampColour = loc("uRampColour");
    p.shellSpacing = loc("uShellSpacing");
    p.shellCount = loc("uShellCount");
    p.firstShell = loc("uFirstShell");
    p.lengthScale = loc("uLengthScale");
    p.phase = loc("uPhase");
    p.waveScale = loc("uWaveScale");
    p.stiffness = loc("uStiffness");
    p.bend = loc("uBend");
    p.motionScale = loc("uMotionScale");
    p.motionMaxBend = loc("uMotionMaxBend");
    p.paletteSize = loc("uPaletteSize");
    p.morphWeightCount = loc("uMorphWeightCount");
    p.opacityExponent = loc("uOpacityExponent");
    p.groomAngle = loc("uGroomAngle");
    p.groomProfile = loc("uGroomProfile");
    p.gravity = loc("uGravity");
    p.gravityStrength = loc("uGravityStrength");
    p.strandDensity = loc("uStrandDensity");
    p.taper = loc("uTaper");
    p.lengthVariation = loc("uLengthVariation");
    p.curl = loc("uCurl");
    p.clumping = loc("uClumping");
    p.clumps = loc("uClumps");
    p.authored = loc("uAuthored");
    p.authoredSpacing = loc("uAuthoredSpacing");
    p.viewportHalf = loc("uViewportHalf");
    p.finTipFirst = loc("uFinTipFirst");
    p.finStrength = loc("uFinStrength");
    p.finFade = loc("uFinFade");
    p.spanFilter = loc("uSpanFilter");
    p.footprintFilter = loc("uFootprintFilter");
    p.modelLinear = loc("uModelLinear");
    p.normalMatrix = loc("uNormalMatrix");
    p.eyeFromOrigin = loc("uEyeFromOrigin");
    p.ambientSH = loc("uAmbientSH");
    p.lightDirection = loc("uLightDirection");
    p.lightRadiance = loc("uLightRadiance");
    p.occlusion = loc("uOcclusion");
    p.occlusionCurve = loc("uOcclusionCurve");
    p.normalBlend = loc("uNormalBlend");
    p.wrap = loc("uWrap");
    p.primaryColour = loc("uPrimaryColour");
    p.primaryExponent = loc("uPrimaryExponent");
    p.primaryShift = loc("uPrimaryShift");
    p.secondaryColour = loc("uSecondaryColour");
    p.secondaryExponent = loc("uSecondaryExponent");
    p.secondaryShift = loc("uSecondaryShift");
    p.rimColour = loc("uRimColour");
    p.rimPower = loc("uRimPower");
    p.rimFocus = loc("uRimFocus");
    p.maskScale = loc("uMaskScale");
    p.maskSeed = loc("uMaskSeed");
    // Samplers never change units: set them once, leaving the caller's
    // program bound (this may run outside a frame, e.g. at construction).
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    glUseProgram(id);
    glUniform1i(loc("uDiffuse"), 0);
    glUniform1i(loc("uAlphaMap"), 1);
    glUniform1i(loc("uLengthMap"), 2);
    glUniform1i(loc("uDirectionMap"), 3);
    glUniform1i(loc("uPalette"), GLint(kPaletteUnit));
    glUniform1i(loc("uMorphDeltas"), GLint(kMorphDeltaUnit));
    glUniform1i(loc("uMorphWeights"), GLint(kMorphWeightUnit));
    glUniform1i(loc("uPrefiltered"), GLint(kPrefilteredUnit));
    const GLuint block = glGetUniformBlockIndex(id, "ShellColours");
    if (block != GL_INVALID_INDEX)
        glUniformBlockBinding(id, block, kShellColoursBinding);
    glUseProgram(GLuint(previous));
    return m_programs.emplace(f.key(), std::move(p)).first->second;
}

} // namespace fur::gl
