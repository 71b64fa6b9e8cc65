#pragma once
// Compiling and linking GLSL programs; failures carry the shader's name and
// the driver's log to the caller as fur::Error.

#include "gl_handle.hpp"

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

} // namespace fur::gl
