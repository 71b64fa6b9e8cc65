# fur_core: the Qt-free library. src/ has one folder per module (base,
# preset, mesh, image, texture, render, reference; docs/architecture.md);
# sources are picked up by folder, so a new concept is one new .hpp/.cpp
# pair and nothing else to edit.
file(GLOB_RECURSE FUR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

add_library(fur_core STATIC ${FUR_CORE_SOURCES})
target_include_directories(fur_core
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(fur_core PUBLIC GLM_FORCE_CXX17)
target_link_libraries(fur_core
    PUBLIC glm::glm
    PRIVATE fur_warnings fur_embedded_shaders fur_embedded_presets PkgConfig::OIIO TinyGLTF::TinyGLTF
            nlohmann_json::nlohmann_json PkgConfig::EPOXY PkgConfig::EGL PkgConfig::XXHASH Threads::Threads)
# Procedural textures must give the same bytes on every machine: no fused
# multiply-add contraction that some targets would apply and others not.
target_compile_options(fur_core PRIVATE -ffp-contract=off)

# The CPU reference renderer is the oracle in every accuracy test: optimise it
# even in debug builds, or those tests take minutes instead of seconds.
file(GLOB FUR_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/reference/*.cpp)
set_source_files_properties(${FUR_REFERENCE_SOURCES} PROPERTIES COMPILE_OPTIONS "-O2")
