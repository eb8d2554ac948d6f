lightlab_add_module(geometry
  SOURCES normals.cpp shapes.cpp teapot.cpp teapot_data.cpp
  DEPS glm::glm fmt::fmt
  TESTS normals_test.cpp shapes_test.cpp teapot_test.cpp)
