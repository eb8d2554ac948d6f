# global: the global-illumination solvers beyond the lecture's local model (issue 27), starting
# with progressive radiosity (radiosity.h): form factors from element vertices to shooting
# patches, exact for the unoccluded polygon (form_factor.h) times the visible fraction by
# Embree's ray queries, or by hemicubes drawn by the CPU rasterizer (raster/), the first shot of
# OpenGL's lights through the lighting core; and photon mapping (photon.h: global and caustic
# maps in nanoflann's kd-trees, final gathering, the picture as an HdrImage). L2: it knows
# scene/, raster/ and what they know; its display scene is drawn by any renderer.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(hwy REQUIRED)
find_package(nanoflann REQUIRED)

lightlab_add_module(global
  SOURCES form_factor.cpp form_factor_batch.cpp hemicube.cpp photon.cpp radiosity.cpp sampling.cpp
          pathtrace.cpp radiosity_view.cpp
  DEPS lightlab::scene lightlab::raster lightlab::fixed lightlab::lighting lightlab::geometry lightlab::image embree TBB::tbb hwy::hwy nanoflann::nanoflann
  TESTS form_factor_test.cpp photon_test.cpp radiosity_test.cpp sampling_test.cpp pathtrace_test.cpp
  TEST_DEPS lightlab::render)
if(LIGHTLAB_BUILD_TESTS)
  target_compile_definitions(global_test PRIVATE LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endif()
