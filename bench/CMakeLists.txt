# bench/: lightlab-bench (lightlab's CPU renderer against Mesa llvmpipe through OSMesa, side by
# side, each run in its own process; ray tracing against POV-Ray) and lightlab-microbench (Google Benchmark, the stages).
# The scenes live in a small library both share. Nothing here is a unit test; bench_smoke only
# checks that lightlab-bench --quick runs and prints its table.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIGHTLAB_BENCH_OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(benchmark REQUIRED)

add_library(lightlab_bench_scenes STATIC bench_scenes.cpp flops.cpp)
target_include_directories(lightlab_bench_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_bench_scenes PUBLIC lightlab::scene lightlab::geometry fmt::fmt
                      PRIVATE lightlab_warnings)

add_executable(lightlab-bench lightlab_bench.cpp mesa_renderer.cpp pov_runner.cpp
                              radiosity_bench.cpp photon_bench.cpp report.cpp)
find_package(TBB REQUIRED)
target_compile_definitions(lightlab-bench PRIVATE
                           LIGHTLAB_BENCH_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
# tests/mesa's gl_state.h (the scene's GL state, shared with the differential tests) and
# osmesa_context.h.
target_include_directories(lightlab-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesa)
target_link_libraries(lightlab-bench PRIVATE lightlab_bench_scenes lightlab_alloc_counter lightlab::render lightlab::trace lightlab::global TBB::tbb lightlab::codegen lightlab::scene
                      lightlab::geometry lightlab::image CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json PkgConfig::LIGHTLAB_BENCH_OSMESA
                      lightlab_warnings)
target_compile_definitions(lightlab-bench PRIVATE
  LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# The photon row's scene (examples/scenes/cornell_box_glass.json).
target_compile_definitions(lightlab-bench PRIVATE LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

add_executable(lightlab-microbench microbench.cpp)
target_link_libraries(lightlab-microbench PRIVATE lightlab_bench_scenes lightlab::render
                      lightlab::trace lightlab::lighting lightlab::scene lightlab::geometry benchmark::benchmark
                      lightlab_warnings)

add_test(NAME bench_smoke COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:lightlab-bench>
                                  -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 60)

# lightlab-bits: hashes of every bench scene's colour and depth (scripts/same-bits.sh).
add_executable(lightlab-bits bits.cpp)
target_link_libraries(lightlab-bits PRIVATE lightlab_bench_scenes lightlab::render lightlab_warnings)
