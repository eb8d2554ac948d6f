# install_test: cmake --install of this build into a temporary prefix, then find_package(lightlab)
# and pkg-config lightlab-gl from a project outside the tree (install_test.sh says the steps).
# subproject_test: add_subdirectory(lightlab) configures with none of the tests', bench's, CLI's
# or studio's dependencies (GoogleTest, CLI11, Google Benchmark, Dear ImGui, GLFW, OSMesa).
# Neither runs under the sanitizers: the installed archives would need the sanitizer runtimes.
if(LIGHTLAB_SANITIZE OR LIGHTLAB_FUZZ OR NOT LIGHTLAB_INSTALL OR NOT LIGHTLAB_BUILD_CLI
   OR NOT LIGHTLAB_BUILD_STUDIO)
  return()
endif()

add_test(NAME install_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_COMMAND} ${CMAKE_GENERATOR}
                 ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER})
set_tests_properties(install_test PROPERTIES TIMEOUT 300)

add_test(NAME subproject_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/subproject_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/subproject ${CMAKE_COMMAND} ${CMAKE_GENERATOR}
                 ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER})
set_tests_properties(subproject_test PROPERTIES TIMEOUT 120)
