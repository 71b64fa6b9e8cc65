find_package(CLI11 REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# The bench plot (Cairo), a library of its own so tests/cli can check it.
add_library(fur_plot STATIC plot.cpp)
target_include_directories(fur_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fur_plot PUBLIC fur_core PRIVATE fur_warnings PkgConfig::CAIRO)

add_executable(fur main.cpp cli_options.cpp render_command.cpp check_command.cpp file_commands.cpp diff_command.cpp
                   bench_command.cpp bench_report.cpp frame_breakdown.cpp stage_options.cpp)
target_link_libraries(fur PRIVATE fur_core fur_reference fur_plot fur_warnings CLI11::CLI11)
# fur export --web copies the web runtime the build assembles (runtimes/);
# $FUR_WEB_RUNTIME names another copy of that folder.
add_dependencies(fur fur_web_runtime)
target_compile_definitions(fur PRIVATE FUR_WEB_RUNTIME_DIR="${FUR_WEB_RUNTIME_DIR}")
