# libFuzzer targets, built only in the `fuzz` preset (clang, with
# -fsanitize=fuzzer-no-link,address,undefined on all project code). ctest
# runs the seed generator, then each target for FUR_FUZZ_SECONDS; a crash,
# a sanitizer report or an abort fails the test and leaves the input in
# build/fuzz/artifacts/.
set(FUR_FUZZ_SECONDS 60 CACHE STRING "How long ctest runs each fuzz target")
# Fixed, so that a failing run replays the same inputs; 0 lets libFuzzer pick
# a new seed each run (a wider search, not a reproducible gate).
set(FUR_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for the ctest fuzz runs (0: random)")

add_library(fur_fuzz_input STATIC file_input.cpp)
target_link_libraries(fur_fuzz_input PRIVATE fur_warnings)

function(fur_fuzz_target name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE fur_core fur_fuzz_input fur_warnings)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
fur_fuzz_target(fuzz_preset preset_fuzzer.cpp)
fur_fuzz_target(fuzz_gltf gltf_fuzzer.cpp)
fur_fuzz_target(fuzz_glb gltf_fuzzer.cpp)
target_compile_definitions(fuzz_glb PRIVATE FUR_FUZZ_GLB)
fur_fuzz_target(fuzz_image image_fuzzer.cpp)

add_executable(fur_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(fur_fuzz_seeds PRIVATE fur_core TinyGLTF::TinyGLTF fur_warnings)
target_link_options(fur_fuzz_seeds PRIVATE -fsanitize=address,undefined)

set(seeds ${CMAKE_BINARY_DIR}/fuzz-seeds)
set(corpus ${CMAKE_BINARY_DIR}/fuzz-corpus)
set(artifacts ${CMAKE_BINARY_DIR}/artifacts)
add_test(NAME fuzz_seeds COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:fur_fuzz_seeds> ${seeds})
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)
foreach(kind preset gltf glb image)
    file(MAKE_DIRECTORY ${corpus}/${kind} ${artifacts})
    add_test(NAME fuzz_${kind}
             COMMAND $<TARGET_FILE:fuzz_${kind}> -max_total_time=${FUR_FUZZ_SECONDS} -seed=${FUR_FUZZ_SEED} -timeout=10 -rss_limit_mb=4096
                     -max_len=1048576 -print_final_stats=1 -artifact_prefix=${artifacts}/${kind}-
                     ${corpus}/${kind} ${seeds}/${kind})
    # Leaks are checked; only third-party frames are suppressed (full
    # stacks, so the suppressions can see the library that allocated).
    set_tests_properties(fuzz_${kind} PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz TIMEOUT 600
        ENVIRONMENT "ASAN_OPTIONS=fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
