# Shaders are compiled into fur_core as a generated source in the build tree
# (never committed), so executables need no files beside them. Each is
# embedded by its name alone: modules/*.glsl are what the entry shaders'
# `#include "name.glsl"` lines name (gl/shader_program.hpp, assembleShader).
file(GLOB FUR_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
     ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/modules/*.glsl)
fur_embed_files(fur_embedded_shaders embeddedShaders ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
                ${FUR_SHADER_FILES})
