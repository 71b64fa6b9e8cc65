#pragma once
// Compiling and linking GLSL programs; failures carry the shader's name and
// the driver's log to the caller as fur::Error.

#include "gl_handle.hpp"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fur::gl {

// `defines` are inserted as "#define NAME" lines after the #version line, so
// one source serves every feature variant. `name` appears in error messages.
Program buildProgram(std::string_view name, std::string_view vertexSource, std::string_view fragmentSource,
                     const std::vector<std::string>& defines = {});

// Source of an embedded shader file ("shell.vert"); throws if absent.
std::string_view embeddedShaderSource(std::string_view fileName);

// An embedded entry shader with its `#include "module.glsl"` lines replaced
// by those embedded modules (shaders/modules/), each once, the first time it
// is named, modules including theirs in turn. `#line` directives give every
// file a source string number of its own (the entry 0, the modules from 1 in
// the order they come), so the driver's log names a line of the file it is
// in; a compile error lists which number is which file. Throws fur::Error
// naming the file and line of an include of a module that is not embedded.
std::string assembleShader(std::string_view entryName);
// ... from `files` (a file's source by its name, nullopt when there is none).
using ShaderFiles = std::function<std::optional<std::string_view>(std::string_view)>;
std::string assembleShader(std::string_view entryName, const ShaderFiles& files);

} // namespace fur::gl
