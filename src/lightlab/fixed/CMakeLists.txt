# fixed: the fixed-function vocabulary (raster state, textures and the texture environment, the
# shading models) and one names table per enum. L0: it knows lighting/ (the colour-material
# enums it names) and image/ (textureFromImage), nothing above.
lightlab_add_module(fixed
  SOURCES texture.cpp
  DEPS lightlab::lighting lightlab::image glm::glm fmt::fmt
  TESTS fixed_test.cpp)
