# Editor tests: QtTest in a real window. Qt's offscreen platform has no
# OpenGL here, so they run on the xcb platform under xvfb-run. No gdb stack
# dump on a crash: under ASan, gdb attaching takes minutes.
find_package(Qt6 REQUIRED COMPONENTS Test)
find_program(XVFB_RUN xvfb-run REQUIRED)

file(GLOB FUR_EDITOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_executable(furstudio_editor_tests ${FUR_EDITOR_TEST_SOURCES})
set_target_properties(furstudio_editor_tests PROPERTIES AUTOMOC ON)
target_link_libraries(furstudio_editor_tests PRIVATE furstudio_editor fur_test_support Qt6::Test fur_warnings)
# The painting tests render a saved preset with the command-line tool too.
target_compile_definitions(furstudio_editor_tests PRIVATE FUR_CLI="$<TARGET_FILE:fur>")
add_dependencies(furstudio_editor_tests fur)

add_test(NAME editor_tests
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:furstudio_editor_tests>)
set_tests_properties(editor_tests PROPERTIES LABELS editor ENVIRONMENT "QT_QPA_PLATFORM=xcb;QTEST_DISABLE_STACK_DUMP=1" TIMEOUT 900)

# The unattended modes on bad input: stderr and a non-zero exit, never a dialog.
add_test(NAME editor_unattended_errors
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${CMAKE_CURRENT_SOURCE_DIR}/unattended_test.sh
                 $<TARGET_FILE:furstudio>)
set_tests_properties(editor_unattended_errors PROPERTIES LABELS editor ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                                                         TIMEOUT 300)

# The editor links no oracle code (core/CMakeLists.txt: fur_reference is the
# tests' and the CLI's): no fur::reference:: symbol in the program.
add_test(NAME editor_links_no_reference
         COMMAND sh -c "nm -C \"$0\" | grep -c 'fur::reference::' | grep -qx 0" $<TARGET_FILE:furstudio>)
set_tests_properties(editor_links_no_reference PROPERTIES LABELS editor)
