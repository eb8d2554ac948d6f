# libFuzzer targets (Clang only, LIGHTLAB_FUZZ=ON; tests/fuzz/run.sh builds and runs them):
# fuzz_model_import feeds bytes to importModel, fuzz_lighting_json to loadLightingState,
# fuzz_scene_json to loadScene. The
# libraries they reach are instrumented for coverage here, and everything runs under ASan + UBSan.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "LIGHTLAB_FUZZ needs Clang (libFuzzer); the fuzz targets are not built")
  return()
endif()

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
foreach(lib lightlab_lighting lightlab_geometry lightlab_image lightlab_fixed lightlab_scene)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
  endif()
endforeach()

# No fuzzer reaches the shading kernel (they parse JSON and models): it is linked, not run, and
# at -O0 Clang compiles it in 3 s instead of 118 s at -O3 (three SIMD targets, EMU128's the most).
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/lightlab/lighting/shade.cpp
                            DIRECTORY ${PROJECT_SOURCE_DIR}/src/lightlab/lighting
                            PROPERTIES COMPILE_OPTIONS -O0)

foreach(target fuzz_model_import fuzz_lighting_json fuzz_scene_json)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE lightlab::scene lightlab_warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
endforeach()
