find_package(hwy REQUIRED)

lightlab_add_module(lighting
  SOURCES errors.cpp material.cpp light.cpp light_model.cpp lighting_state.cpp normals.cpp
          placement.cpp shade.cpp simd.cpp
  DEPS glm::glm fmt::fmt hwy::hwy
  TESTS shade_test.cpp state_test.cpp visibility_test.cpp)
# The lighting kernel gives the same bits on every SIMD target: no fused multiply-add.
target_compile_options(lightlab_lighting PRIVATE -ffp-contract=off)
# The sanitizer build keeps ASan and UBSan on the kernel but not ASan's use-after-scope checks
# there: the kernel's functions inline thousands of vector locals, each scope's poisoned and
# unpoisoned, and GCC's points-to analysis and stack-slot partitioning grow with the square of
# them (shade.cpp at -O1 -g1: 314 s of CI's critical path with them, 85 s without).
if(LIGHTLAB_SANITIZE)
  set_source_files_properties(shade.cpp PROPERTIES COMPILE_OPTIONS
                                                   -fno-sanitize-address-use-after-scope)
endif()
