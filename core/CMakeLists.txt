# fur_core: the Qt-free library. Sources are picked up by folder so that a
# new concept is one new .hpp/.cpp pair and nothing else to edit.
file(GLOB FUR_CORE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/gl/*.cpp)

add_library(fur_core STATIC ${FUR_CORE_SOURCES} ${FUR_EMBEDDED_SHADERS_CPP})
target_include_directories(fur_core
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${FUR_EMBEDDED_SHADERS_DIR})
target_compile_definitions(fur_core PUBLIC GLM_FORCE_CXX17 PRIVATE FUR_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
target_link_libraries(fur_core
    PUBLIC glm::glm
    PRIVATE fur_warnings PkgConfig::OIIO TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
            PkgConfig::EPOXY PkgConfig::EGL Threads::Threads)
add_dependencies(fur_core fur_embedded_shaders)
# Procedural textures must give the same bytes on every machine: no fused
# multiply-add contraction that some targets would apply and others not.
target_compile_options(fur_core PRIVATE -ffp-contract=off)

# The CPU reference renderer is the oracle in every accuracy test: optimise it
# even in debug builds, or those tests take minutes instead of seconds.
file(GLOB FUR_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/reference_*.cpp)
set_source_files_properties(${FUR_REFERENCE_SOURCES} PROPERTIES COMPILE_OPTIONS "-O2")
