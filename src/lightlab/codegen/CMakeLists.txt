# codegen: the OpenGL 1.x C code of a scene (the studio's "copy as C" and `lightlab code`) and the
# POV-Ray export (`lightlab code --pov`, tested against the real povray). Its
# test compiles the generated programs with the system C compiler against OSMesa and compares
# their pictures with raster::render's (render/).
lightlab_add_module(codegen
  SOURCES codegen.cpp program.cpp pov.cpp
  DEPS lightlab::scene lightlab::fixed lightlab::lighting lightlab::geometry fmt::fmt
  TESTS codegen_test.cpp program_test.cpp pov_test.cpp
  TEST_DEPS lightlab::render lightlab::image lightlab_test_scenes)
if(LIGHTLAB_BUILD_TESTS)
  target_compile_definitions(codegen_test PRIVATE
    LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    LIGHTLAB_CODEGEN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/codegen_test_work")
endif()
