find_package(GTest REQUIRED)
include(GoogleTest)

# fur_gtest(TARGET LABEL SHARDS [SLOW PATTERN]): registers a GoogleTest
# binary twice over. Each case on its own, labelled LABEL (LABEL-slow for the
# cases PATTERN matches), to run by name: ctest --preset dev-cases -R Name.
# And SHARDS processes that split the cases between them
# (GTEST_TOTAL_SHARDS), labelled LABEL-shard: what scripts/test runs, since
# starting a process costs 0.4 s here (OpenImageIO's libraries), more than
# most cases take (231 core cases: 134 s as processes, 11 s as one). One
# label per test, so that `-L core` finds all three kinds.
function(fur_gtest target label shards)
    cmake_parse_arguments(ARG "" "SLOW" "" ${ARGN})
    if(ARG_SLOW)
        gtest_discover_tests(${target} TEST_FILTER "-${ARG_SLOW}" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
        gtest_discover_tests(${target} TEST_FILTER "${ARG_SLOW}" DISCOVERY_TIMEOUT 60
                             PROPERTIES LABELS ${label}-slow)
    else()
        gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
    endif()
    math(EXPR last "${shards} - 1")
    foreach(i RANGE ${last})
        add_test(NAME ${target}.shard${i}of${shards} COMMAND ${target})
        set_tests_properties(${target}.shard${i}of${shards} PROPERTIES LABELS ${label}-shard
            ENVIRONMENT "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${i}")
    endforeach()
endfunction()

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
fur_gtest(fur_core_tests core 3 SLOW "TextureCache.AThousandSeedEditsStayUnderTheBound")

# Tests on a surfaceless EGL context (no display needed).
file(GLOB FUR_GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
if(FUR_GL_TEST_SOURCES)
    add_executable(fur_gl_tests ${FUR_GL_TEST_SOURCES})
    target_link_libraries(fur_gl_tests PRIVATE fur_core fur_test_support fur_warnings GTest::gtest_main GTest::gmock
        PkgConfig::EPOXY)
    # White-box access to the GL layer (shader errors) for these tests only.
    target_include_directories(fur_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
    # 8 shards: under asan 4 took up to 782 s each, near the 900 s a test may take.
    fur_gtest(fur_gl_tests gl 8 SLOW "*Convergence*:ShaderVariantsGl.EveryCombination*")
endif()

add_subdirectory(bench)

# The command-line tool, driven as a user would.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
    add_subdirectory(cli)
endif()

# The three.js runtime's fast unit tests (node --test, no browser: the shader
# assembly, the refusals, the wind; docs/web-runtime.md).
add_test(NAME three_runtime_unit COMMAND node --import ${PROJECT_SOURCE_DIR}/runtimes/three/tools/three_path.mjs
         --test ${PROJECT_SOURCE_DIR}/runtimes/three/test/)
set_tests_properties(three_runtime_unit PROPERTIES LABELS web)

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
fur_gtest(fur_stress_tests stress 2 SLOW "Degenerate.AMillionTrianglesRenderFinite")

# The fuzz targets replaying their seed corpora once (libFuzzer runs them in
# the fuzz preset, scripts/test --full).
add_subdirectory(fuzz)

# Under the sanitizers: leak checking catches a leak in project code even
# with the GL stack's own leaks suppressed.
if(FUR_SANITIZE)
    add_executable(fur_leak_canary sanitizers/leak_canary.cpp)
    target_link_libraries(fur_leak_canary PRIVATE fur_core fur_warnings)
    add_test(NAME leak_canary COMMAND fur_leak_canary)
    # Exactly the canary's 256 bytes: Mesa's leaks suppressed, the project's
    # caught, under the leak options scripts/test runs every test with.
    set_tests_properties(leak_canary PROPERTIES LABELS sanitizers
        PASS_REGULAR_EXPRESSION "SUMMARY: AddressSanitizer: 256 byte\\(s\\) leaked in 1 allocation"
        ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:intercept_tls_get_addr=0;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp")
endif()
