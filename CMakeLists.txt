cmake_minimum_required(VERSION 3.25)
project(FurStudio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FUR_BUILD_TESTS "Build the tests" ON)
option(FUR_BUILD_EDITOR "Build the Qt editor" ON)
option(FUR_WARNINGS_AS_ERRORS "Treat warnings in project code as errors" OFF)
option(FUR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FUR_FUZZ "Build the libFuzzer targets only (needs clang; the fuzz preset)" OFF)

# ccache, where installed (scripts/install-deps does), makes a rebuild of
# unchanged sources in a fresh build folder nearly free.
find_program(FUR_CCACHE ccache)
if(FUR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_C_COMPILER_LAUNCHER ${FUR_CCACHE})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${FUR_CCACHE})
endif()

# Warnings for project targets only (third-party headers come in as SYSTEM).
add_library(fur_warnings INTERFACE)
target_compile_options(fur_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null)
if(FUR_WARNINGS_AS_ERRORS)
    target_compile_options(fur_warnings INTERFACE -Werror)
endif()

if(FUR_FUZZ)
    # Coverage for libFuzzer and the sanitizers on every project target; the
    # fuzz targets add -fsanitize=fuzzer (libFuzzer's main) when linking.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

if(FUR_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake package names /usr/include/opencv4 even when
# OpenCV is not installed; its pkg-config file has no such problem.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(Threads REQUIRED)

include(cmake/FurEmbed.cmake)
add_subdirectory(shaders)
add_subdirectory(presets)
add_subdirectory(core)
if(FUR_FUZZ)
    enable_testing()
    add_subdirectory(tests/fuzz)
    return()
endif()
add_subdirectory(runtimes)
add_subdirectory(app)

if(FUR_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
