# gpu: GLSL generated for the lighting state, std140 uniform mirrors, a headless EGL context and
# an OpenGL 3.3 core / ES 3.0 renderer of Scenes. GL and EGL come through libepoxy. raster/ for its
# shadow-map fitting alone (raster/shadow_map.h: the CPU's views, the same matrices).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

lightlab_add_module(gpu
  SOURCES glsl.cpp uniforms.cpp context.cpp renderer.cpp shadows.cpp
  DEPS lightlab::scene lightlab::raster lightlab::fixed lightlab::lighting lightlab::geometry lightlab::image PkgConfig::EPOXY fmt::fmt ${CMAKE_DL_LIBS}
  TESTS glsl_test.cpp gpu_render_test.cpp gpu_shade_test.cpp gpu_es_test.cpp gpu_shadow_test.cpp
        gpu_lsan_options_test.cpp
  TEST_DEPS lightlab::render lightlab::global lightlab_test_scenes)

# Sanitizer builds keep the driver's libraries loaded to the end (context.cpp: pinDriverLibraries).
if(LIGHTLAB_SANITIZE)
  target_compile_definitions(lightlab_gpu PRIVATE LIGHTLAB_SANITIZE=1)
endif()
