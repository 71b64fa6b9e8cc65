add_library(fur_test_support STATIC test_support.cpp gl_fixture.cpp stress_support.cpp gltf_writer.cpp test_meshes.cpp)
target_include_directories(fur_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fur_test_support PUBLIC fur_core fur_reference GTest::gtest nlohmann_json::nlohmann_json PRIVATE fur_warnings PkgConfig::EPOXY)
