lightlab_add_module(lighting
  SOURCES errors.cpp material.cpp light.cpp light_model.cpp lighting_state.cpp normals.cpp
          placement.cpp shade.cpp
  DEPS glm::glm fmt::fmt
  TESTS shade_test.cpp state_test.cpp)
