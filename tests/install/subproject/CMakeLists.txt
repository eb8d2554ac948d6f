# A project that embeds lightlab's source tree with add_subdirectory, as its users' would: it
# gets the library targets and none of the programs or tests (subproject_test.sh configures it
# with their dependencies hidden).
cmake_minimum_required(VERSION 3.25)
project(lightlab_subproject LANGUAGES C CXX)

add_subdirectory(${LIGHTLAB_SOURCE_DIR} lightlab)

foreach(target lightlab::lightlab lightlab::lighting lightlab::render lightlab::gl)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "add_subdirectory(lightlab) defines no ${target}")
  endif()
endforeach()
foreach(target lightlab lightlab-studio lightlab-bench shade_test gl_test lightlab_test_scenes)
  if(TARGET ${target})
    message(FATAL_ERROR "add_subdirectory(lightlab) builds ${target} (its default is OFF there)")
  endif()
endforeach()

add_executable(shade_point ../consumer/shade_point.cpp)
target_link_libraries(shade_point PRIVATE lightlab::lighting)
add_executable(render_cube ../consumer/render_cube.cpp)
target_link_libraries(render_cube PRIVATE lightlab::lightlab)
add_executable(gl_pixel ../gl_pixel.c)
target_link_libraries(gl_pixel PRIVATE lightlab::gl)
