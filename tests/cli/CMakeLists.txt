# End-to-end tests of the lightlab binary: run it on the files in data/ (as the working
# directory) and check exit statuses, printed numbers and error messages. stb_image decodes the
# JPEG, BMP and TGA files it writes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(cli_test cli_test.cpp render_cli_test.cpp code_cli_test.cpp output_cli_test.cpp
                        input_cli_test.cpp examples_cli_test.cpp)
target_link_libraries(cli_test PRIVATE lightlab::image nlohmann_json::nlohmann_json fmt::fmt GTest::gtest_main
                                       PkgConfig::STB lightlab_warnings)
target_compile_definitions(cli_test PRIVATE
  LIGHTLAB_BINARY="$<TARGET_FILE:lightlab>"
  LIGHTLAB_CLI_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(cli_test lightlab)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)

# scripts/cornell-box.py writes examples/scenes/cornell_box.json and its models from the
# published data (../shared/data): the committed files must be exactly its output.
set(LIGHTLAB_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "The team's shared data (the Cornell box as published)")
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND EXISTS "${LIGHTLAB_SHARED_DATA}/cornell_box.csv")
  add_test(NAME cornell_box_script
           COMMAND sh -c "rm -rf \"$1\" && \"$2\" \"$3/scripts/cornell-box.py\" \"$4\" \"$1\" && diff -r \"$1/examples/scenes/models/cornell_box\" \"$3/examples/scenes/models/cornell_box\" && diff \"$1/examples/scenes/cornell_box.json\" \"$3/examples/scenes/cornell_box.json\" && diff \"$1/examples/scenes/cornell_box_glass.json\" \"$3/examples/scenes/cornell_box_glass.json\""
                   cornell_box_script "${CMAKE_CURRENT_BINARY_DIR}/cornell_box_script"
                   "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}" "${LIGHTLAB_SHARED_DATA}")
else()
  message(STATUS "cornell_box_script not registered: needs python3 and ${LIGHTLAB_SHARED_DATA}")
endif()
