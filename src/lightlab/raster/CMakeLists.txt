find_package(hwy REQUIRED)

lightlab_add_module(raster
  SOURCES bins.cpp clip.cpp cluster_lanes.cpp clusters.cpp depth.cpp draw.cpp fog.cpp framebuffer.cpp lines.cpp perpixel.cpp pipeline.cpp pixels.cpp polygon.cpp
          project.cpp shadow_lookup.cpp shadow_map.cpp shadow_plan.cpp small.cpp span.cpp stage.cpp texture.cpp texture_lanes.cpp tiles.cpp transform.cpp
          triangle_setup.cpp triangles.cpp vertex.cpp workers.cpp
  DEPS lightlab::fixed lightlab::lighting lightlab::geometry lightlab::image fmt::fmt Threads::Threads hwy::hwy
  TESTS fog_test.cpp pipeline_batch_test.cpp pipeline_clip_test.cpp pipeline_fragments_test.cpp
        pipeline_framebuffer_test.cpp pipeline_lines_test.cpp
        pipeline_submission_test.cpp pipeline_threads_test.cpp pipeline_triangles_test.cpp
        pipeline_vertex_test.cpp raster_test.cpp texture_test.cpp)
# The SIMD span kernel computes exactly what the one-pixel path computes: no fused multiply-add.
target_compile_options(lightlab_raster PRIVATE -ffp-contract=off)

# Lines and points against Mesa llvmpipe (OSMesa), the reference OpenGL.
if(NOT LIGHTLAB_BUILD_TESTS)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIGHTLAB_RASTER_OSMESA IMPORTED_TARGET osmesa)
if(LIGHTLAB_RASTER_OSMESA_FOUND)
  add_executable(raster_mesa_test pipeline_mesa_test.cpp)
  target_include_directories(raster_mesa_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesa)
  target_link_libraries(raster_mesa_test PRIVATE lightlab_raster PkgConfig::LIGHTLAB_RASTER_OSMESA
                        GTest::gtest_main lightlab_warnings)
  gtest_discover_tests(raster_mesa_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
