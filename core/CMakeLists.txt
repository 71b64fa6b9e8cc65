# The Qt-free core, in four libraries by layer (docs/architecture.md,
# "Targets"). src/ has one folder per module; sources are picked up by
# folder, so a new concept is one new .hpp/.cpp pair and nothing else to edit.
#
#   fur_data       base, image, texture, preset, mesh, groom, lighting,
#                  material, sources, scene: the data and its files (OpenImageIO,
#                  tinygltf, JSON)
#   fur_rules      the GL-free rules of the render module: shell plan and
#                  model, hidden-shell rule, fur scale, cameras, posed frames;
#                  and exchange, the glTF fur export and import
#   fur_gl         the renderer: GL wrappers, shader programs, offscreen EGL
#   fur_reference  the CPU oracle: linked by the tests and the CLI's
#                  `render --reference`, `check` and `bench`, never by the editor
#   fur_core       all but the reference, for the programs that draw
set(FUR_CORE_SRC ${CMAKE_CURRENT_SOURCE_DIR}/src)

file(GLOB FUR_DATA_SOURCES CONFIGURE_DEPENDS
     ${FUR_CORE_SRC}/base/*.cpp ${FUR_CORE_SRC}/image/*.cpp ${FUR_CORE_SRC}/texture/*.cpp
     ${FUR_CORE_SRC}/preset/*.cpp ${FUR_CORE_SRC}/mesh/*.cpp ${FUR_CORE_SRC}/groom/*.cpp
     ${FUR_CORE_SRC}/lighting/*.cpp ${FUR_CORE_SRC}/material/*.cpp ${FUR_CORE_SRC}/sources/*.cpp
     ${FUR_CORE_SRC}/scene/*.cpp)
# The render module's files that draw nothing: no GL header in any of them.
set(FUR_RULES_SOURCES
    ${FUR_CORE_SRC}/render/camera.cpp ${FUR_CORE_SRC}/render/content_hash.cpp
    ${FUR_CORE_SRC}/render/fur_scale.cpp ${FUR_CORE_SRC}/render/hidden_shells.cpp
    ${FUR_CORE_SRC}/render/packed_shell_texels.cpp ${FUR_CORE_SRC}/render/posed_frame.cpp
    ${FUR_CORE_SRC}/render/prefiltered_shells.cpp ${FUR_CORE_SRC}/render/shell_groups.cpp
    ${FUR_CORE_SRC}/render/shell_model.cpp ${FUR_CORE_SRC}/render/shell_plan.cpp)
# The glTF fur export and import (docs/gltf-extension.md): the fur scale is the rules'.
file(GLOB FUR_EXCHANGE_SOURCES CONFIGURE_DEPENDS ${FUR_CORE_SRC}/exchange/*.cpp)
list(APPEND FUR_RULES_SOURCES ${FUR_EXCHANGE_SOURCES})
file(GLOB FUR_GL_SOURCES CONFIGURE_DEPENDS ${FUR_CORE_SRC}/render/*.cpp ${FUR_CORE_SRC}/render/gl/*.cpp
     ${FUR_CORE_SRC}/render/passes/*.cpp)
list(REMOVE_ITEM FUR_GL_SOURCES ${FUR_RULES_SOURCES})
file(GLOB FUR_REFERENCE_SOURCES CONFIGURE_DEPENDS ${FUR_CORE_SRC}/reference/*.cpp)

function(fur_core_library target)
    add_library(${target} STATIC ${ARGN})
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${FUR_CORE_SRC})
    target_compile_definitions(${target} PUBLIC GLM_FORCE_CXX17)
    target_link_libraries(${target} PUBLIC glm::glm PRIVATE fur_warnings)
    # Procedural textures must give the same bytes on every machine: no fused
    # multiply-add contraction that some targets would apply and others not.
    target_compile_options(${target} PRIVATE -ffp-contract=off)
endfunction()

fur_core_library(fur_data ${FUR_DATA_SOURCES})
target_link_libraries(fur_data
    PRIVATE fur_embedded_presets PkgConfig::OIIO TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
            PkgConfig::XXHASH Threads::Threads)

# MikkTSpace tangents are made at every upload of a mesh without them
# (hash maps over every corner): optimised even in debug builds, or a
# million-triangle mesh waits seconds for them.
set_source_files_properties(${FUR_CORE_SRC}/mesh/mikktspace.cpp PROPERTIES COMPILE_OPTIONS "-O2")
# The picker's hierarchy is walked by every ray the reference traces to a
# shadowing light through the body and every shell (reference_occluder,
# reference_fur_occluder): optimised for the same reason as the reference.
set_source_files_properties(${FUR_CORE_SRC}/mesh/mesh_picker.cpp PROPERTIES COMPILE_OPTIONS "-O2")

fur_core_library(fur_rules ${FUR_RULES_SOURCES})
target_link_libraries(fur_rules PUBLIC fur_data PRIVATE PkgConfig::XXHASH TinyGLTF::TinyGLTF
                                                        nlohmann_json::nlohmann_json)

fur_core_library(fur_gl ${FUR_GL_SOURCES})
target_link_libraries(fur_gl PUBLIC fur_rules PRIVATE fur_embedded_shaders PkgConfig::EPOXY PkgConfig::EGL)

fur_core_library(fur_reference ${FUR_REFERENCE_SOURCES})
target_link_libraries(fur_reference PUBLIC fur_rules)
# The CPU reference renderer is the oracle in every accuracy test: optimise it
# even in debug builds, or those tests take minutes instead of seconds.
target_compile_options(fur_reference PRIVATE -O2)

add_library(fur_core INTERFACE)
target_link_libraries(fur_core INTERFACE fur_gl)
