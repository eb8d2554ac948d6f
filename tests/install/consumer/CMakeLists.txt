# A project that uses an installed lightlab as its users' would: find_package(lightlab) from
# CMAKE_PREFIX_PATH, nothing of lightlab's source tree. install_test.sh configures, builds and
# runs it against the build's install in a temporary prefix.
cmake_minimum_required(VERSION 3.25)
project(lightlab_consumer LANGUAGES C CXX)

find_package(lightlab 0.1 REQUIRED)

# One module alone: the lighting core. (C++20 comes with the targets: the headers need it.)
add_executable(shade_point shade_point.cpp)
target_link_libraries(shade_point PRIVATE lightlab::lighting)

# The whole library: a scene file parsed and drawn by the CPU renderer.
add_executable(render_cube render_cube.cpp)
target_link_libraries(render_cube PRIVATE lightlab::lightlab)

# liblightlab-gl through its CMake target (install_test.sh builds the same file with pkg-config).
add_executable(gl_pixel ../gl_pixel.c)
set_target_properties(gl_pixel PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(gl_pixel PRIVATE lightlab::gl)
