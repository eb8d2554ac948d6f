# render: a Scene prepared for a backend and drawn by the CPU pipeline (raster::render,
# raster::Renderer): per-object lighting and pipeline state, the vertex fill the pipeline calls
# back into. L2: it knows scene/ and raster/ (and what they know), nothing beside or above.
find_package(hwy REQUIRED)

lightlab_add_module(render
  SOURCES render.cpp shadows.cpp
  DEPS lightlab::raster lightlab::scene lightlab::fixed lightlab::lighting lightlab::geometry
       lightlab::image fmt::fmt Threads::Threads hwy::hwy
  TESTS render_test.cpp shadows_test.cpp)
# The vertex fill computes exactly what raster's transform kernels compute: no fused multiply-add.
target_compile_options(lightlab_render PRIVATE -ffp-contract=off)
if(NOT LIGHTLAB_BUILD_TESTS)
  return()
endif()
target_compile_definitions(render_test PRIVATE
  LIGHTLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden/raster"
  LIGHTLAB_GALLERY_DIR="${PROJECT_SOURCE_DIR}/docs/gallery")

add_executable(raster_alloc_test alloc_test.cpp)
target_link_libraries(raster_alloc_test PRIVATE lightlab_render lightlab_alloc_counter
                      GTest::gtest_main lightlab_warnings)
gtest_discover_tests(raster_alloc_test DISCOVERY_TIMEOUT 60)
