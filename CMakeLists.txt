cmake_minimum_required(VERSION 3.25)
project(lightlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(LIGHTLAB_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(LIGHTLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIGHTLAB_MESA_TESTS "Build the differential tests against Mesa (OSMesa)" ON)
option(LIGHTLAB_FUZZ "Build the libFuzzer targets in tests/fuzz (Clang only)" OFF)
option(LIGHTLAB_BENCH "Build bench/ (lightlab vs Mesa llvmpipe)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(LightlabModule)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# The SIMD kernels (lighting/shade.cpp, raster/span.cpp) are compiled for these Highway targets
# and pick the best one at run time: AVX-512 (AVX3), AVX2, and the portable one (HWY_SCALAR with
# GCC 12, any CPU). SSSE3, SSE4 and AVX3_DL are left out: each target is a full copy of the
# kernels (build time), SSE-only CPUs are over ten years old, and AVX3_DL adds nothing the kernels
# use. Every target gives the same bits (tests Shade.SameBitsOnEveryTarget and
# Pipeline.SimdSpansEqualTheOnePixelPath run each one).
set(LIGHTLAB_HWY_DISABLED_TARGETS "(HWY_SSSE3|HWY_SSE4|HWY_AVX3_DL)")
add_compile_definitions("HWY_DISABLED_TARGETS=${LIGHTLAB_HWY_DISABLED_TARGETS}")

enable_testing()
include(GoogleTest)

add_subdirectory(src/lightlab/lighting)
add_subdirectory(src/lightlab/image)
add_subdirectory(src/lightlab/geometry)
add_subdirectory(src/lightlab/fixed)
add_subdirectory(src/lightlab/scene)
add_subdirectory(src/lightlab/raster)
add_subdirectory(src/lightlab/render)
add_subdirectory(src/lightlab/gpu)
add_subdirectory(src/lightlab/codegen)
add_subdirectory(src/lightlab/gl)
add_subdirectory(apps/lightlab)
add_subdirectory(apps/studio)
add_subdirectory(tests)
if(LIGHTLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(LIGHTLAB_BENCH)
  add_subdirectory(bench)
endif()
