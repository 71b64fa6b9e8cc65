find_package(CLI11 REQUIRED)
add_executable(fur main.cpp cli_options.cpp render_command.cpp check_command.cpp file_commands.cpp diff_command.cpp
                   bench_command.cpp bench_report.cpp plot.cpp plot_font.cpp)
target_link_libraries(fur PRIVATE fur_core fur_warnings CLI11::CLI11)
