# End-to-end tests of the lightlab binary: run it on the files in data/ (as the working
# directory) and check exit statuses, printed numbers and error messages. stb_image decodes the
# JPEG, BMP and TGA files it writes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(cli_test cli_test.cpp render_cli_test.cpp code_cli_test.cpp output_cli_test.cpp
                        input_cli_test.cpp)
target_link_libraries(cli_test PRIVATE lightlab::image nlohmann_json::nlohmann_json fmt::fmt GTest::gtest_main
                                       PkgConfig::STB lightlab_warnings)
target_compile_definitions(cli_test PRIVATE
  LIGHTLAB_BINARY="$<TARGET_FILE:lightlab>"
  LIGHTLAB_CLI_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(cli_test lightlab)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)
