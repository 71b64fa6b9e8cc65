#include "shader_program.hpp"

#include "base/embedded_file.hpp"

#include <fur/base/error.hpp>

#include <algorithm>

namespace fur::gl {

namespace {

std::string withDefines(std::string_view source, const std::vector<std::string>& defines)
{
    std::string text(source);
    std::size_t insertAt = 0;
    if (text.rfind("#version", 0) == 0)
        insertAt = text.find('\n') + 1;
    std::string block;
    for (const std::string& d : defines)
        block += "#define " + d + "\n";
    text.insert(insertAt, block);
    return text;
}

// The driver's log of a shader or program object.
template <void (*GetIv)(GLuint, GLenum, GLint*), void (*GetLog)(GLuint, GLsizei, GLsizei*, GLchar*)>
std::string infoLog(GLuint object)
{
    GLint length = 0;
    GetIv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    GetLog(object, length, nullptr, log.data());
    return log.c_str();
}

void getShaderiv(GLuint o, GLenum e, GLint* v)
{
    glGetShaderiv(o, e, v);
}
void getShaderLog(GLuint o, GLsizei n, GLsizei* l, GLchar* t)
{
    glGetShaderInfoLog(o, n, l, t);
}
void getProgramiv(GLuint o, GLenum e, GLint* v)
{
    glGetProgramiv(o, e, v);
}
void getProgramLog(GLuint o, GLsizei n, GLsizei* l, GLchar* t)
{
    glGetProgramInfoLog(o, n, l, t);
}

Shader compile(std::string_view name, GLenum stage, const std::string& source)
{
    Shader shader(glCreateShader(stage));
    const char* text = source.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE)
        throw Error::at(std::string(name) + (stage == GL_VERTEX_SHADER ? " (vertex)" : " (fragment)"),
                        "compile", infoLog<getShaderiv, getShaderLog>(shader.id()));
    return shader;
}

} // namespace

Program buildProgram(std::string_view name, std::string_view vertexSource, std::string_view fragmentSource,
                     const std::vector<std::string>& defines)
{
    const Shader vs = compile(name, GL_VERTEX_SHADER, withDefines(vertexSource, defines));
    const Shader fs = compile(name, GL_FRAGMENT_SHADER, withDefines(fragmentSource, defines));
    Program program(glCreateProgram());
    glAttachShader(program.id(), vs.id());
    glAttachShader(program.id(), fs.id());
    glLinkProgram(program.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE)
        throw Error::at(name, "link", infoLog<getProgramiv, getProgramLog>(program.id()));
    glDetachShader(program.id(), vs.id());
    glDetachShader(program.id(), fs.id());
    return program;
}

std::string_view embeddedShaderSource(std::string_view fileName)
{
    if (const EmbeddedFile* f = findEmbedded(embeddedShaders(), fileName))
        return f->content;
    throw Error::at("fur_core", "shaders", "no embedded shader named '" + std::string(fileName) + "'");
}

} // namespace fur::gl
