add_executable(fur main.cpp arguments.cpp render_command.cpp file_commands.cpp)
target_link_libraries(fur PRIVATE fur_core fur_warnings)
