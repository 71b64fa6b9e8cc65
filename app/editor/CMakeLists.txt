# furstudio: the Qt 6 editor. Everything but main() is a static library so
# the editor tests (tests/editor) drive the same window the user gets.
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets OpenGLWidgets)

file(GLOB FUR_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(REMOVE_ITEM FUR_EDITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(furstudio_editor STATIC ${FUR_EDITOR_SOURCES})
set_target_properties(furstudio_editor PROPERTIES AUTOMOC ON)
target_include_directories(furstudio_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(furstudio_editor PUBLIC fur_core Qt6::Widgets Qt6::OpenGLWidgets PRIVATE fur_warnings)

add_executable(furstudio main.cpp)
target_link_libraries(furstudio PRIVATE furstudio_editor fur_warnings)
