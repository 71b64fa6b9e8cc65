#include "shader_program.hpp"

#include "base/embedded_file.hpp"

#include <fur/base/error.hpp>

#include <algorithm>
#include <optional>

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

constexpr std::string_view kSourcesMark = "// source strings:";

struct Assembly {
    const ShaderFiles& files;
    std::vector<std::string> names; // index: the source string number
    std::string text;
};

void expand(std::string_view fileName, std::string_view source, Assembly& out)
{
    const int number = int(out.names.size());
    out.names.emplace_back(fileName);
    int line = 0;
    std::size_t at = 0;
    while (at < source.size()) {
        const std::size_t end = std::min(source.find('\n', at), source.size());
        const std::string_view text = source.substr(at, end - at);
        at = end + 1;
        ++line;
        constexpr std::string_view kInclude = "#include \"";
        if (text.rfind(kInclude, 0) != 0) {
            out.text.append(text).append("\n");
            // The entry's first line is #version: its lines go on from 2
            // after the variant's #define lines (withDefines) are put here.
            if (line == 1 && number == 0 && text.rfind("#version", 0) == 0)
                out.text += "#line 2 0\n";
            continue;
        }
        const std::size_t close = text.find('"', kInclude.size());
        if (close == std::string_view::npos)
            throw Error::at(std::string(fileName), "line " + std::to_string(line),
                            "an #include without its closing quote");
        const std::string module(text.substr(kInclude.size(), close - kInclude.size()));
        if (std::find(out.names.begin(), out.names.end(), module) != out.names.end()) {
            out.text += "\n"; // included already: the line stays, empty
            continue;
        }
        const std::optional<std::string_view> moduleSource = out.files(module);
        if (!moduleSource)
            throw Error::at(std::string(fileName), "line " + std::to_string(line),
                            "no shader module named '" + module + "' (shaders/modules/)");
        out.text += "#line 1 " + std::to_string(out.names.size()) + "\n";
        expand(module, *moduleSource, out);
        out.text += "#line " + std::to_string(line + 1) + " " + std::to_string(number) + "\n";
    }
}

// The "n file" legend assembleShader leaves in a comment at the end, for
// an error message ("" for a source without one).
std::string sourceLegend(const std::string& source)
{
    const std::size_t at = source.rfind(kSourcesMark);
    if (at == std::string::npos)
        return "";
    return "\n(" + source.substr(at + 3, source.find('\n', at) - at - 3) + ")";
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
                        "compile", infoLog<getShaderiv, getShaderLog>(shader.id()) + sourceLegend(source));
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

std::string assembleShader(std::string_view entryName, const ShaderFiles& files)
{
    const std::optional<std::string_view> entry = files(entryName);
    if (!entry)
        throw Error::at("fur_core", "shaders", "no shader named '" + std::string(entryName) + "'");
    Assembly assembly{files, {}, {}};
    expand(entryName, *entry, assembly);
    std::string legend(kSourcesMark);
    for (std::size_t i = 0; i < assembly.names.size(); ++i)
        legend += (i ? ", " : " ") + std::to_string(i) + " " + assembly.names[i];
    return assembly.text + legend + "\n";
}

std::string assembleShader(std::string_view entryName)
{
    return assembleShader(entryName, [](std::string_view name) -> std::optional<std::string_view> {
        if (const EmbeddedFile* f = findEmbedded(embeddedShaders(), name))
            return f->content;
        return std::nullopt;
    });
}

} // namespace fur::gl
