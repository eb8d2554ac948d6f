# trace: the Whitted ray tracer (trace::render, trace::Renderer): Embree 3 for the BVH and ray
# queries, oneTBB for the tiles (Embree's own tasking system, so the two share one thread pool),
# the lighting core for every hit. L2: it knows scene/ and what scene/ knows, and raster/ only for
# the texture sampler (raster/texture.h), so that textures are sampled as the rasterizer samples.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(hwy REQUIRED)

lightlab_add_module(trace
  SOURCES frame.cpp trace.cpp
  DEPS lightlab::scene lightlab::raster lightlab::fixed lightlab::lighting lightlab::geometry
       lightlab::image embree TBB::tbb hwy::hwy
  TESTS trace_test.cpp trace_global_test.cpp
  TEST_DEPS lightlab::render lightlab_test_scenes)
# Eye positions computed as render/'s vertex fill computes them, and the same bits on every SIMD
# target trace.cpp is compiled for (its AVX2 and AVX-512 ones have FMA): no fused multiply-add.
target_compile_options(lightlab_trace PRIVATE -ffp-contract=off)
