find_package(GTest REQUIRED)
include(GoogleTest)

# What several test binaries share (a temporary folder, the EGL fixture, the
# stress figures), included as <furtest/...>.
add_subdirectory(support)

# Tests that need no GL context.
file(GLOB FUR_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(fur_core_tests ${FUR_CORE_TEST_SOURCES})
target_link_libraries(fur_core_tests PRIVATE fur_core fur_test_support fur_warnings GTest::gtest_main GTest::gmock
    PkgConfig::OIIO TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
target_compile_definitions(fur_core_tests PRIVATE FUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# White-box access to private core pieces (the reference rasteriser's fill rule).
target_include_directories(fur_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
gtest_discover_tests(fur_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Tests on a surfaceless EGL context (no display needed).
file(GLOB FUR_GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
if(FUR_GL_TEST_SOURCES)
    add_executable(fur_gl_tests ${FUR_GL_TEST_SOURCES})
    target_link_libraries(fur_gl_tests PRIVATE fur_core fur_test_support fur_warnings GTest::gtest_main GTest::gmock
        PkgConfig::EPOXY)
    # White-box access to the GL layer (shader errors) for these tests only.
    target_include_directories(fur_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
    gtest_discover_tests(fur_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
endif()

add_subdirectory(bench)

# The command-line tool, driven as a user would.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
    add_subdirectory(cli)
endif()

# Source formatting follows the committed .clang-format.
add_test(NAME clang_format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
set_tests_properties(clang_format_check PROPERTIES LABELS style)

# The Qt editor, driven through its window under Xvfb.
if(TARGET furstudio_editor)
    add_subdirectory(editor)
endif()

# Numerical stress tests (GL, with the CPU reference where it applies): long
# sessions, far from the origin, degenerate geometry, extreme parameters,
# float textures. Each prints "[stress] case: figure" (docs/stress.md).
file(GLOB FUR_STRESS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stress/*.cpp)
add_executable(fur_stress_tests ${FUR_STRESS_TEST_SOURCES})
target_link_libraries(fur_stress_tests PRIVATE fur_core fur_test_support fur_warnings GTest::gtest_main GTest::gmock
    PkgConfig::EPOXY)
gtest_discover_tests(fur_stress_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stress)

# Under the sanitizers: leak checking catches a leak in project code even
# with the GL stack's own leaks suppressed.
if(FUR_SANITIZE)
    add_executable(fur_leak_canary sanitizers/leak_canary.cpp)
    target_link_libraries(fur_leak_canary PRIVATE fur_core fur_warnings)
    add_test(NAME leak_canary COMMAND fur_leak_canary)
    # Exactly the canary's 256 bytes: Mesa's leaks suppressed, the project's caught.
    set_tests_properties(leak_canary PROPERTIES LABELS sanitizers
        PASS_REGULAR_EXPRESSION "SUMMARY: AddressSanitizer: 256 byte\\(s\\) leaked in 1 allocation"
        ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp")
endif()
