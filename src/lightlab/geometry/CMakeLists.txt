lightlab_add_module(geometry
  SOURCES geometry.cpp
  DEPS glm::glm fmt::fmt)
