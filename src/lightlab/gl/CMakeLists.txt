# liblightlab-gl: the OpenGL 1.x lighting subset as a C ABI (GL/gl.h, GL/osmesa.h, GLU's
# gluPerspective/gluLookAt, GLUT's solids) over raster::Pipeline. The sources build once as PIC
# objects with hidden visibility; the shared library exports exactly the C entry points
# (lightlab-gl.map), and gl_test links the same objects to test the C++ state machine directly.

# The static modules linked into the shared library must be position independent.
set_property(TARGET lightlab_lighting lightlab_geometry lightlab_image lightlab_fixed
             lightlab_raster PROPERTY POSITION_INDEPENDENT_CODE ON)

add_library(lightlab_gl_objects OBJECT
  api.cpp api_clip.cpp api_eval.cpp api_fog.cpp api_fragments.cpp api_lighting.cpp api_lists.cpp
  api_matrices.cpp api_pixels.cpp api_polygon.cpp api_query.cpp api_raster.cpp api_small.cpp
  api_textures.cpp assembly.cpp
  context.cpp context_accum.cpp context_caps.cpp context_clip.cpp context_eval.cpp
  context_fog.cpp context_fragments.cpp context_lines.cpp context_lighting.cpp context_lists.cpp
  context_matrices.cpp context_pixels.cpp context_polygon.cpp context_query.cpp context_raster.cpp
  context_shadows.cpp context_small.cpp context_textures.cpp context_vertex.cpp eval.cpp glu_glut.cpp
  glut_teapot.cpp osmesa.cpp pixel_store.cpp procs.cpp)
# Mesa's evaluator arithmetic, operation for operation: no fused multiply-adds.
set_source_files_properties(eval.cpp context_eval.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_sources(lightlab_gl_objects PRIVATE api_select.cpp context_select.cpp)
target_sources(lightlab_gl_objects PRIVATE api_attrib.cpp context_attrib.cpp)
# Selection and feedback round as Mesa's C clipper does: no multiply-add the source does not spell.
set_source_files_properties(context_select.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_target_properties(lightlab_gl_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(lightlab_gl_objects PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(lightlab_gl_objects
  PUBLIC lightlab::raster lightlab::fixed lightlab::lighting glm::glm fmt::fmt Threads::Threads
         lightlab_sanitize
  PRIVATE lightlab_warnings)

set(gl_map ${CMAKE_CURRENT_SOURCE_DIR}/lightlab-gl.map)
add_library(lightlab_gl SHARED)
add_library(lightlab::gl ALIAS lightlab_gl)
set_target_properties(lightlab_gl PROPERTIES OUTPUT_NAME lightlab-gl LINK_DEPENDS ${gl_map})
target_link_libraries(lightlab_gl PRIVATE lightlab_gl_objects)
target_link_options(lightlab_gl PRIVATE -Wl,--version-script=${gl_map})
# Every symbol resolved at link time — except under the sanitizers, whose runtime a shared
# library leaves to the executable (Clang links it there only).
if(NOT LIGHTLAB_SANITIZE AND NOT LIGHTLAB_FUZZ)
  target_link_options(lightlab_gl PRIVATE -Wl,--no-undefined)
endif()
# Programs built against it include the system's GL/gl.h and GL/osmesa.h, and
# "lightlab/gl/glext_lightlab.h" for the extension.
target_include_directories(lightlab_gl INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(lightlab_gl PROPERTIES EXPORT_NAME gl)

if(NOT LIGHTLAB_BUILD_TESTS)
  return()
endif()
add_executable(gl_test gl_test.cpp context_query_test.cpp entry_test.cpp eval_test.cpp shadows_test.cpp)
target_sources(gl_test PRIVATE select_test.cpp attrib_test.cpp)
# gl_test also draws scenes with the CPU renderer (render/) to compare with the C API, and reads
# the entry points' sources (entry_test.cpp: each runs through entry.h's guard).
target_link_libraries(gl_test PRIVATE lightlab_gl_objects lightlab::render GTest::gtest_main
                      lightlab_warnings)
target_compile_definitions(gl_test PRIVATE LIGHTLAB_GL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(gl_test DISCOVERY_TIMEOUT 60)

# examples/gl/shadows.c, the shadow extension's example: a C99 program against the shared
# library (Mesa has no such enum, so tests/gl cannot pair it with a Mesa build). It checks its
# own picture against geometry and writes shadows.png.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIGHTLAB_GL_STB QUIET IMPORTED_TARGET stb)
endif()
if(LIGHTLAB_GL_STB_FOUND)
  add_executable(gl_example_shadows ${PROJECT_SOURCE_DIR}/examples/gl/shadows.c)
  set_target_properties(gl_example_shadows PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                      C_EXTENSIONS OFF OUTPUT_NAME shadows)
  target_compile_options(gl_example_shadows PRIVATE -Wall -Wextra -Werror -pedantic)
  target_include_directories(gl_example_shadows PRIVATE ${PROJECT_SOURCE_DIR}/examples/gl
                                                        ${PROJECT_SOURCE_DIR}/tests/gl)
  target_link_libraries(gl_example_shadows PRIVATE lightlab_gl PkgConfig::LIGHTLAB_GL_STB m
                                                   lightlab_sanitize)
  add_test(NAME gl_example_shadows COMMAND gl_example_shadows ${CMAKE_CURRENT_BINARY_DIR})
endif()
