# lightlab-studio: the lecture's demos (lights & materials, light positioning, shading models,
# beyond the local model: shadows and ray tracing) in
# a GLFW window with Dear ImGui (Debian's libimgui-dev, which carries the GLFW and OpenGL 3
# backends), drawing through the GPU renderer (lightlab::gpu) or the CPU renderer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(lightlab_studio_core STATIC
  key_events.cpp params.cpp script.cpp studio.cpp view.cpp overlay.cpp orbit.cpp demos/widgets.cpp
  demos/lights_materials.cpp demos/light_positioning.cpp demos/shading_models.cpp
  demos/global.cpp demos/interreflection.cpp)
target_include_directories(lightlab_studio_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The models the lights demo offers (data/models, made by scripts/make-models.py).
target_compile_definitions(lightlab_studio_core
  PRIVATE LIGHTLAB_SHIPPED_MODELS_DIR="${PROJECT_SOURCE_DIR}/data/models"
          # The Cornell box of the interreflection demo (LIGHTLAB_EXAMPLES_DIR overrides it).
          LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_link_libraries(lightlab_studio_core
  PUBLIC lightlab::gpu lightlab::render lightlab::trace lightlab::global lightlab::codegen
         lightlab::scene
         lightlab::lighting
         lightlab::geometry lightlab::image PkgConfig::IMGUI PkgConfig::GLFW3 fmt::fmt
         nlohmann_json::nlohmann_json
  PRIVATE lightlab_warnings)

add_executable(lightlab-studio main.cpp)
target_link_libraries(lightlab-studio PRIVATE lightlab_studio_core CLI11::CLI11 lightlab_warnings)

# Parameter registry and script parser: no window needed.
if(NOT LIGHTLAB_BUILD_TESTS)
  return()
endif()
add_executable(studio_test key_events_test.cpp params_test.cpp script_test.cpp)
target_link_libraries(studio_test PRIVATE lightlab_studio_core GTest::gtest_main lightlab_warnings)
gtest_discover_tests(studio_test DISCOVERY_TIMEOUT 60)
