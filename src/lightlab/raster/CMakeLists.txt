lightlab_add_module(raster
  SOURCES raster.cpp texture.cpp
  DEPS lightlab::lighting lightlab::scene lightlab::image fmt::fmt Threads::Threads
  TESTS raster_test.cpp texture_test.cpp)
target_compile_definitions(raster_test PRIVATE
  LIGHTLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden/raster")
target_compile_definitions(raster_test PRIVATE LIGHTLAB_GALLERY_DIR="${PROJECT_SOURCE_DIR}/docs/gallery")
