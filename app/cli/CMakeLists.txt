add_executable(fur main.cpp arguments.cpp render_command.cpp file_commands.cpp diff_command.cpp bench_command.cpp
                   bench_report.cpp plot.cpp plot_font.cpp)
target_link_libraries(fur PRIVATE fur_core fur_warnings)
