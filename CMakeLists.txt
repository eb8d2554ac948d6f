cmake_minimum_required(VERSION 3.25)
project(lightlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(LIGHTLAB_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(LIGHTLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIGHTLAB_MESA_TESTS "Build the differential tests against Mesa (OSMesa)" ON)
option(LIGHTLAB_FUZZ "Build the libFuzzer targets in tests/fuzz (Clang only)" OFF)
# What is built beside the libraries. Each defaults to ON when lightlab is the top-level project
# and OFF under add_subdirectory(lightlab), where only the libraries (and their dependencies:
# GLM, nlohmann-json, fmt, Highway, stb, libepoxy, optionally Assimp) are needed.
option(LIGHTLAB_BUILD_TESTS "Build the tests (GoogleTest, OSMesa, Xvfb)" ${PROJECT_IS_TOP_LEVEL})
option(LIGHTLAB_BUILD_CLI "Build the lightlab command (CLI11)" ${PROJECT_IS_TOP_LEVEL})
option(LIGHTLAB_BUILD_STUDIO "Build lightlab-studio (CLI11, Dear ImGui, GLFW)" ${PROJECT_IS_TOP_LEVEL})
option(LIGHTLAB_BENCH "Build bench/ (lightlab vs Mesa llvmpipe; CLI11, Google Benchmark)"
       ${PROJECT_IS_TOP_LEVEL})
option(LIGHTLAB_INSTALL "Add the install rules (cmake --install; docs: README.md, Installing)"
       ${PROJECT_IS_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(LightlabModule)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
if(LIGHTLAB_BUILD_CLI OR LIGHTLAB_BUILD_STUDIO OR LIGHTLAB_BENCH)
  find_package(CLI11 REQUIRED)
endif()
if(LIGHTLAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
find_package(Threads REQUIRED)

# The SIMD kernels (lighting/shade.cpp, raster/span.cpp) are compiled for these Highway targets
# and pick the best one at run time: AVX-512 (AVX3), AVX2, and the portable one (HWY_SCALAR with
# GCC 12, any CPU). SSSE3, SSE4 and AVX3_DL are left out: each target is a full copy of the
# kernels (build time), SSE-only CPUs are over ten years old, and AVX3_DL adds nothing the kernels
# use. Every target gives the same bits (tests Shade.SameBitsOnEveryTarget and
# Pipeline.SimdSpansEqualTheOnePixelPath run each one).
set(LIGHTLAB_HWY_DISABLED_TARGETS "(HWY_SSSE3|HWY_SSE4|HWY_AVX3_DL)")
add_compile_definitions("HWY_DISABLED_TARGETS=${LIGHTLAB_HWY_DISABLED_TARGETS}")

if(LIGHTLAB_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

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
add_subdirectory(src/lightlab/trace)
add_subdirectory(src/lightlab/global)
# The lightlab::lightlab target: every module of the C++ library.
add_library(lightlab_all INTERFACE)
add_library(lightlab::lightlab ALIAS lightlab_all)
set_target_properties(lightlab_all PROPERTIES EXPORT_NAME lightlab)
get_property(lightlab_modules GLOBAL PROPERTY LIGHTLAB_MODULES)
target_link_libraries(lightlab_all INTERFACE ${lightlab_modules})

if(LIGHTLAB_BUILD_CLI)
  add_subdirectory(apps/lightlab)
endif()
if(LIGHTLAB_BUILD_STUDIO)
  add_subdirectory(apps/studio)
endif()
if(LIGHTLAB_BUILD_TESTS)
  add_subdirectory(tests)
elseif(LIGHTLAB_BENCH)
  add_subdirectory(tests/support)  # the bench's allocation counter
endif()
if(LIGHTLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(LIGHTLAB_BENCH)
  add_subdirectory(bench)
endif()
if(LIGHTLAB_INSTALL)
  include(LightlabInstall)
endif()
