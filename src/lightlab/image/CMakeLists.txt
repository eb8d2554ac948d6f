find_package(PkgConfig REQUIRED)
find_package(OpenEXR 3 REQUIRED CONFIG)  # linear pictures (.exr): hdr.cpp
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

lightlab_add_module(image
  SOURCES image.cpp png.cpp image_file.cpp output_file.cpp diff.cpp text.cpp hdr.cpp
  DEPS glm::glm fmt::fmt
  TESTS image_test.cpp png_test.cpp output_file_test.cpp diff_test.cpp text_test.cpp
        hdr_test.cpp
  TEST_DEPS PkgConfig::STB)
# stb is an implementation detail: no public header includes it. The test writes grey and 16-bit
# PNGs with stb_image_write directly, to check readPng's conversions.
target_link_libraries(lightlab_image PRIVATE PkgConfig::STB)
# OpenEXR is an implementation detail too: hdr.h holds only lightlab's types.
target_link_libraries(lightlab_image PRIVATE OpenEXR::OpenEXR)
