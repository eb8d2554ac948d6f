# End-to-end tests of lightlab-studio under Xvfb: each test writes a script, runs the studio on
# its own X server (xvfb-run), and checks the screenshots, saved scenes and generated C code.
add_executable(studio_e2e_test studio_e2e_test.cpp)
target_link_libraries(studio_e2e_test PRIVATE lightlab::image lightlab::render lightlab::scene
                      fmt::fmt GTest::gtest_main lightlab_warnings)
target_compile_definitions(studio_e2e_test PRIVATE
  LIGHTLAB_STUDIO_BINARY="$<TARGET_FILE:lightlab-studio>"
  LIGHTLAB_BINARY="$<TARGET_FILE:lightlab>"
  LIGHTLAB_STUDIO_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work"
  LIGHTLAB_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  LIGHTLAB_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/data/models")
add_dependencies(studio_e2e_test lightlab-studio lightlab)
# Mesa's and X11's own allocations are not ours to leak-check; everything else ASan checks.
gtest_discover_tests(studio_e2e_test DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
