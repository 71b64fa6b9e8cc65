find_package(benchmark REQUIRED)

# Google Benchmark for the CPU hot paths. Figures worth quoting come from
# the release preset: cmake --preset release -DFUR_BUILD_TESTS=ON.
file(GLOB FUR_CPU_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(fur_cpu_bench ${FUR_CPU_BENCH_SOURCES})
target_link_libraries(fur_cpu_bench PRIVATE fur_core fur_warnings benchmark::benchmark)

# In ctest only as a smoke run: every benchmark runs once and must not fail.
add_test(NAME fur_cpu_bench_smoke COMMAND fur_cpu_bench --benchmark_min_time=0.0001)
set_tests_properties(fur_cpu_bench_smoke PROPERTIES LABELS bench TIMEOUT 600)
