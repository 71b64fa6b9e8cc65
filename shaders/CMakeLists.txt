# Shaders and built-in presets are compiled into fur_core as generated
# sources in the build tree (never committed), so executables need no files
# beside them.
file(GLOB FUR_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
     ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
file(GLOB FUR_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/presets/*.json)

set(FUR_EMBEDDED_SHADERS_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated PARENT_SCOPE)
set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(shaders_cpp ${out_dir}/embedded_shaders.cpp)
set(presets_cpp ${out_dir}/embedded_presets.cpp)

add_custom_command(OUTPUT ${shaders_cpp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${shaders_cpp} -DSYMBOL=embeddedShaders "-DINPUTS=${FUR_SHADER_FILES}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${FUR_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding shaders" VERBATIM)
add_custom_command(OUTPUT ${presets_cpp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${presets_cpp} -DSYMBOL=embeddedPresets "-DINPUTS=${FUR_PRESET_FILES}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${FUR_PRESET_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding built-in presets" VERBATIM)

add_custom_target(fur_embedded_shaders DEPENDS ${shaders_cpp} ${presets_cpp})
set(FUR_EMBEDDED_SHADERS_CPP ${shaders_cpp} ${presets_cpp} PARENT_SCOPE)
