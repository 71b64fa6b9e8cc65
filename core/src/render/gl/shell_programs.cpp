#include "shell_programs.hpp"

#include "shader_program.hpp"
#include "uniform_blocks.hpp"

#include <fur/base/error.hpp>
#include <fur/lighting/stage.hpp>

#include <vector>

namespace fur::gl {

namespace {

enum class Show { Lead, Flag, Glued, Count, CountWithPrevious };

// What one entry of FUR_SHELL_FEATURES shows: its name in describe() and
// its #define, or nothing (the same rule for both).
bool shown(Show show, int value, bool previousOn)
{
    switch (show) {
    case Show::Lead:
    case Show::Flag:
    case Show::Glued:
        return value != 0;
    case Show::Count:
        return value > 0;
    case Show::CountWithPrevious:
        return previousOn;
    }
    return false;
}

// The combinations the shaders do not support: each a rule the renderer
// keeps when it picks a frame's features, checked again before a compile.
struct Rule {
    const char* what;
    bool (*broken)(const ShellFeatures&);
};

constexpr Rule kRules[] = {
    {"a shell feature in the base pass (wind, length, correction, groups, prefiltered, motion, groom, strand "
     "shape, fins, probes, packed, hidden-cull need shells)",
     [](const ShellFeatures& f) {
         return !f.shells &&
                (f.wind || f.lengthVertex || f.lengthTexture || f.opacityCorrection || f.shellGroups ||
                 f.prefiltered || f.motion || f.groom || f.strandShape || f.fins || f.probeNoDiffuse ||
                 f.probeNoMask || f.packedMask || f.hiddenShellCull);
     }},
    {"a bare part's pass is the base pass, lit, with its material's colour",
     [](const ShellFeatures& f) { return f.bare && (f.shells || !f.lit || !f.meshColour); }},
    {"mesh-uv without a length map",
     [](const ShellFeatures& f) { return f.lengthMeshUv && !f.lengthTexture; }},
    {"triplanar with tile-by-size (one projection at a time) or on a bare part (nothing of it is tiled)",
     [](const ShellFeatures& f) { return f.triplanar && (f.tileBySize || f.bare); }},
    {"groups and prefiltered layers both",
     [](const ShellFeatures& f) { return f.shellGroups && f.prefiltered; }},
    {"stacked layers without prefiltered ones",
     [](const ShellFeatures& f) { return f.stackedLayers > 0 && !f.prefiltered; }},
    {"lights, lobes or rim unlit",
     [](const ShellFeatures& f) { return !f.lit && (f.lights > 0 || f.lobes || f.rim); }},
    {"self-shadow without lit shells and a light, or on fins or prefiltered layers",
     [](const ShellFeatures& f) {
         return f.selfShadow && (!f.shells || !f.lit || f.lights == 0 || f.fins || f.prefiltered);
     }},
    {"shadow maps without a lit pass, or for a light it does not have",
     [](const ShellFeatures& f) { return f.shadowMap != 0 && (!f.lit || (f.shadowMap >> f.lights) != 0); }},
    {"the shadow caster with anything but the pose (it draws depth alone)",
     [](const ShellFeatures& f) {
         ShellFeatures posed;
         posed.shadowCaster = true;
         posed.skin = f.skin;
         posed.morph = f.morph;
         return f.shadowCaster && f.key() != posed.key();
     }},
    {"the fur caster on anything but plain unlit shells, their pose, placement and strand (it draws their "
     "depth or coverage from a light)",
     [](const ShellFeatures& f) {
         return f.furCaster != 0 &&
                (f.furCaster > 2 || !f.shells || f.lit || f.opacityCorrection || f.shellGroups ||
                 f.prefiltered || f.shadowCaster || f.bare || f.fins || f.probeNoDiffuse || f.probeNoMask ||
                 f.packedMask || f.hiddenShellCull || f.checkNonFinite || f.graded || f.injectNaN);
     }},
    {"more lights than the stage holds",
     [](const ShellFeatures& f) { return f.lights < 0 || f.lights > kMaxStageLights; }},
    {"a lobe mask without a lobe, or two masks",
     [](const ShellFeatures& f) {
         return (f.maskStrand || f.maskNoise) && (!f.lobes || (f.maskStrand && f.maskNoise));
     }},
    {"fins with correction, groups, prefiltered layers, the packed read or hidden-cull (a fin stands on an "
     "edge, seen from the side)",
     [](const ShellFeatures& f) {
         return f.fins && (f.opacityCorrection || f.shellGroups || f.prefiltered || f.stackedLayers > 0 ||
                           f.packedMask || f.hiddenShellCull);
     }},
    {"prefiltered layers lit, shaped or in a mesh's colour (the layers hold the unlit plain shell's "
     "composite "
     "of the preset's diffuse)",
     [](const ShellFeatures& f) { return f.prefiltered && (f.lit || f.strandShape || f.meshColour); }},
    {"a probe on shells that are not plain (grouped, prefiltered, lit or shaped)",
     [](const ShellFeatures& f) {
         return (f.probeNoDiffuse || f.probeNoMask) &&
                (f.shellGroups || f.prefiltered || f.lit || f.strandShape);
     }},
    {"the packed read with a mesh's colour, prefiltered layers, shaped strands or a probe",
     [](const ShellFeatures& f) {
         return f.packedMask &&
                (f.meshColour || f.prefiltered || f.strandShape || f.probeNoDiffuse || f.probeNoMask);
     }},
};

} // namespace

std::uint64_t ShellFeatures::key() const
{
    std::uint64_t key = 0;
    int shift = 0;
#define FUR_SHELL_FEATURE_KEY(member, type, bits, name, define, show)                                        \
    key |= (std::uint64_t(member) & ((std::uint64_t(1) << bits) - 1)) << shift;                              \
    shift += bits;
    FUR_SHELL_FEATURES(FUR_SHELL_FEATURE_KEY)
#undef FUR_SHELL_FEATURE_KEY
    return key;
}

std::string ShellFeatures::describe() const
{
    std::string s;
    bool previousOn = false;
#define FUR_SHELL_FEATURE_NAME(member, type, bits, name, define, show)                                       \
    if (Show::show == Show::Lead)                                                                            \
        s = member ? name : "base";                                                                          \
    else if (shown(Show::show, int(member), previousOn))                                                     \
        s += (Show::show == Show::Flag ? "+" : "") + std::string(name) +                                     \
             (Show::show == Show::Count || Show::show == Show::CountWithPrevious                             \
                  ? std::to_string(int(member))                                                              \
                  : "");                                                                                     \
    previousOn = int(member) != 0;
    FUR_SHELL_FEATURES(FUR_SHELL_FEATURE_NAME)
#undef FUR_SHELL_FEATURE_NAME
    return s;
}

std::vector<std::string> ShellFeatures::defines() const
{
    std::vector<std::string> out;
    bool previousOn = false;
#define FUR_SHELL_FEATURE_DEFINE(member, type, bits, name, define, show)                                     \
    if (shown(Show::show, int(member), previousOn))                                                          \
        out.push_back(std::string(define) +                                                                  \
                      (Show::show == Show::Count || Show::show == Show::CountWithPrevious                    \
                           ? " " + std::to_string(int(member))                                               \
                           : ""));                                                                           \
    previousOn = int(member) != 0;
    FUR_SHELL_FEATURES(FUR_SHELL_FEATURE_DEFINE)
#undef FUR_SHELL_FEATURE_DEFINE
    return out;
}

std::string ShellFeatures::invalidReason() const
{
    // A value wider than its key bits would alias another combination.
#define FUR_SHELL_FEATURE_WIDTH(member, type, bits, name, define, show)                                      \
    if (std::uint64_t(int(member)) >> bits)                                                                  \
        return std::string(#member) + " " + std::to_string(int(member)) + " does not fit its " #bits " bits";
    FUR_SHELL_FEATURES(FUR_SHELL_FEATURE_WIDTH)
#undef FUR_SHELL_FEATURE_WIDTH
    std::string reasons;
    for (const Rule& rule : kRules)
        if (rule.broken(*this))
            reasons += (reasons.empty() ? "" : "; ") + std::string(rule.what);
    return reasons;
}

std::string_view ShellFeatures::vertexEntry() const
{
    if (!shells)
        return "base.vert";
    if (fins)
        return "fins.vert";
    if (prefiltered)
        return stackedLayers > 0 ? "stacked.vert" : "prefiltered.vert";
    return shellGroups ? "grouped.vert" : "shells.vert";
}

std::string_view ShellFeatures::fragmentEntry() const
{
    return shadowCaster || furCaster == 1 ? "shadow.frag" : "fur.frag";
}

const ShellProgram& ShellPrograms::get(const ShellFeatures& f)
{
    const auto found = m_programs.find(f.key());
    if (found != m_programs.end())
        return found->second;

    if (const std::string why = f.invalidReason(); !why.empty())
        throw Error("fur shader [" + f.describe() + "]: not a combination the shaders build: " + why);
    const std::vector<std::string> defines = f.defines();

    ShellProgram p;
    p.program = buildProgram("fur shader [" + f.describe() + "]", assembleShader(f.vertexEntry()),
                             assembleShader(f.fragmentEntry()), defines);
    const GLuint id = p.program.id();
    const auto loc = [id](const char* name) { return glGetUniformLocation(id, name); };
    // Samplers never change units: set them once, leaving the caller's
    // program bound (this may run outside a frame, e.g. at construction).
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    glUseProgram(id);
    glUniform1i(loc("uDiffuse"), 0);
    glUniform1i(loc("uAlphaMap"), 1);
    glUniform1i(loc("uLengthMap"), 2);
    glUniform1i(loc("uDirectionMap"), 3);
    glUniform1i(loc("uCoverageLines"), GLint(kCoverageLinesUnit));
    glUniform1i(loc("uCoverageProfile"), GLint(kCoverageProfileUnit));
    glUniform1i(loc("uPalette"), GLint(kPaletteUnit));
    glUniform1i(loc("uMorphDeltas"), GLint(kMorphDeltaUnit));
    glUniform1i(loc("uMorphWeights"), GLint(kMorphWeightUnit));
    glUniform1i(loc("uPrefiltered"), GLint(kPrefilteredUnit));
    glUniform1i(loc("uShadowMaps"), GLint(kShadowMapUnit));
    glUniform1i(loc("uFurNearest"), GLint(kFurNearestUnit));
    glUniform1i(loc("uFurOpacity"), GLint(kFurOpacityUnit));
    const GLuint block = glGetUniformBlockIndex(id, "ShellColours");
    if (block != GL_INVALID_INDEX)
        glUniformBlockBinding(id, block, kShellColoursBinding);
    bindUniformBlocks(id);
    glUseProgram(GLuint(previous));
    return m_programs.emplace(f.key(), std::move(p)).first->second;
}

} // namespace fur::gl
