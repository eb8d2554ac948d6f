find_package(hwy REQUIRED)

lightlab_add_module(lighting
  SOURCES errors.cpp material.cpp light.cpp light_model.cpp lighting_state.cpp normals.cpp
          placement.cpp shade.cpp simd.cpp
  DEPS glm::glm fmt::fmt hwy::hwy
  TESTS shade_test.cpp state_test.cpp visibility_test.cpp)
# The lighting kernel gives the same bits on every SIMD target: no fused multiply-add.
target_compile_options(lightlab_lighting PRIVATE -ffp-contract=off)
