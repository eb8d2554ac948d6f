cmake_minimum_required(VERSION 3.25)
project(lightlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(LIGHTLAB_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(LIGHTLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIGHTLAB_MESA_TESTS "Build the differential tests against Mesa (OSMesa)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(LightlabModule)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

enable_testing()
include(GoogleTest)

add_subdirectory(src/lightlab/lighting)
add_subdirectory(src/lightlab/image)
add_subdirectory(src/lightlab/geometry)
add_subdirectory(src/lightlab/scene)
add_subdirectory(src/lightlab/raster)
add_subdirectory(apps/lightlab)
add_subdirectory(tests)
