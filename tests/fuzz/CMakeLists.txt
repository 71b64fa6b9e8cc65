# The fuzz targets, two ways:
# - the `fuzz` preset (clang, -fsanitize=fuzzer-no-link,address,undefined on
#   all project code): libFuzzer runs each for FUR_FUZZ_SECONDS from the
#   project's seed corpora (scripts/test --full); a crash, a sanitizer report
#   or an abort fails the test and leaves the input in build/fuzz/artifacts/.
# - every other build with tests: the same targets linked with
#   replay_main.cpp replay the seed corpora once (scripts/test).
add_library(fur_fuzz_input STATIC file_input.cpp)
target_link_libraries(fur_fuzz_input PRIVATE fur_warnings)

# The seeds include the test scenes (tests/support's glTF writer), compiled in
# here: the fuzz preset builds no test support library.
add_executable(fur_fuzz_seeds make_fuzz_seeds.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_meshes.cpp
                              ${PROJECT_SOURCE_DIR}/tests/support/gltf_writer.cpp)
target_include_directories(fur_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(fur_fuzz_seeds PRIVATE fur_core TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json fur_warnings)
set(seeds ${CMAKE_BINARY_DIR}/fuzz-seeds)
set(kinds preset stage gltf glb image)
set(sources_preset preset_fuzzer.cpp)
set(sources_stage stage_fuzzer.cpp)
set(sources_gltf gltf_fuzzer.cpp)
set(sources_glb gltf_fuzzer.cpp)
set(sources_image image_fuzzer.cpp)

if(FUR_FUZZ)
    set(FUR_FUZZ_SECONDS 60 CACHE STRING "How long ctest runs each fuzz target")
    # Fixed, so that a failing run replays the same inputs; 0 lets libFuzzer pick
    # a new seed each run (a wider search, not a reproducible gate).
    set(FUR_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for the ctest fuzz runs (0: random)")
    target_link_options(fur_fuzz_seeds PRIVATE -fsanitize=address,undefined)
    add_test(NAME fuzz_seeds COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:fur_fuzz_seeds>
                                     ${seeds})
else()
    add_test(NAME fuzz_seeds COMMAND fur_fuzz_seeds ${seeds})
endif()
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)

set(corpus ${CMAKE_BINARY_DIR}/fuzz-corpus)
set(artifacts ${CMAKE_BINARY_DIR}/artifacts)
foreach(kind IN LISTS kinds)
    if(FUR_FUZZ)
        set(target fuzz_${kind})
        add_executable(${target} ${sources_${kind}})
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
        file(MAKE_DIRECTORY ${corpus}/${kind} ${artifacts})
        add_test(NAME fuzz_${kind}
                 COMMAND ${target} -max_total_time=${FUR_FUZZ_SECONDS} -seed=${FUR_FUZZ_SEED} -timeout=10
                         -rss_limit_mb=4096 -max_len=1048576 -print_final_stats=1
                         -artifact_prefix=${artifacts}/${kind}- ${corpus}/${kind} ${seeds}/${kind})
        # Leaks are checked; only third-party frames are suppressed (full
        # stacks, so the suppressions can see the library that allocated).
        set_tests_properties(fuzz_${kind} PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz TIMEOUT 600
            ENVIRONMENT "ASAN_OPTIONS=fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
    else()
        set(target fur_fuzz_replay_${kind})
        add_executable(${target} ${sources_${kind}} replay_main.cpp)
        add_test(NAME fuzz_replay_${kind} COMMAND ${target} ${seeds}/${kind})
        set_tests_properties(fuzz_replay_${kind} PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz)
    endif()
    target_link_libraries(${target} PRIVATE fur_core fur_fuzz_input fur_warnings)
    if(kind STREQUAL "glb")
        target_compile_definitions(${target} PRIVATE FUR_FUZZ_GLB)
    endif()
endforeach()
