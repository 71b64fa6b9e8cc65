#include "shell_programs.hpp"

#include "shader_program.hpp"

#include <vector>

namespace fur::gl {

unsigned ShellFeatures::key() const
{
    return unsigned(shells) | unsigned(wind) << 1 | unsigned(lengthVertex) << 2 |
           unsigned(lengthTexture) << 3 | unsigned(opacityCorrection) << 4 | unsigned(shellGroups) << 5;
}

std::string ShellFeatures::describe() const
{
    std::string s = shells ? "shells" : "base";
    if (wind)
        s += "+wind";
    if (lengthVertex)
        s += "+vertex-length";
    if (lengthTexture)
        s += "+length-map";
    if (opacityCorrection)
        s += "+correction";
    if (shellGroups)
        s += "+groups";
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
    if (f.opacityCorrection)
        defines.push_back("FUR_OPACITY_CORRECTION");
    if (f.shellGroups)
        defines.push_back("FUR_SHELL_GROUPS");

    ShellProgram p;
    p.program = buildProgram("fur shader [" + f.describe() + "]", embeddedShaderSource("fur.vert"),
                             embeddedShaderSource("fur.frag"), defines);
    const GLuint id = p.program.id();
    const auto loc = [id](const char* name) { return glGetUniformLocation(id, name); };
    p.modelViewProjection = loc("uModelViewProjection");
    p.uvScale = loc("uUvScale");
    p.uvOffset = loc("uUvOffset");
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
    p.opacityExponent = loc("uOpacityExponent");
    p.authored = loc("uAuthored");
    p.authoredSpacing = loc("uAuthoredSpacing");
    p.viewportHalf = loc("uViewportHalf");
    // Samplers never change units: set them once, leaving the caller's
    // program bound (this may run outside a frame, e.g. at construction).
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    glUseProgram(id);
    glUniform1i(loc("uDiffuse"), 0);
    glUniform1i(loc("uAlphaMap"), 1);
    glUniform1i(loc("uLengthMap"), 2);
    const GLuint block = glGetUniformBlockIndex(id, "ShellColours");
    if (block != GL_INVALID_INDEX)
        glUniformBlockBinding(id, block, kShellColoursBinding);
    glUseProgram(GLuint(previous));
    return m_programs.emplace(f.key(), std::move(p)).first->second;
}

} // namespace fur::gl
