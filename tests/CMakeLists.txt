if(LIGHTLAB_MESA_TESTS)
  add_subdirectory(mesa)
endif()
add_subdirectory(cli)
