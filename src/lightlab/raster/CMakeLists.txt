lightlab_add_module(raster
  SOURCES raster.cpp
  DEPS lightlab::lighting lightlab::scene lightlab::image fmt::fmt Threads::Threads
  TESTS raster_test.cpp)
