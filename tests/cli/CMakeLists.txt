add_executable(fur_cli_tests cli_test.cpp gltf_export_test.cpp web_preview_test.cpp)
target_link_libraries(fur_cli_tests PRIVATE fur_core fur_test_support fur_warnings GTest::gtest_main GTest::gmock)
target_compile_definitions(fur_cli_tests PRIVATE FUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FUR_CLI="$<TARGET_FILE:fur>")
if(FUR_SANITIZE)
    target_compile_definitions(fur_cli_tests PRIVATE FUR_SANITIZED)
endif()
add_dependencies(fur_cli_tests fur)
fur_gtest(fur_cli_tests cli 3 SLOW "Cli.BenchQuickWritesTableCsvAndPlot")

# The plot fur bench draws (app/cli's fur_plot).
add_executable(fur_plot_tests plot_test.cpp)
target_link_libraries(fur_plot_tests PRIVATE fur_plot fur_warnings GTest::gtest_main GTest::gmock)
fur_gtest(fur_plot_tests cli 1)
