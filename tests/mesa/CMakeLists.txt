# Differential tests against Mesa (OSMesa, llvmpipe): the reference OpenGL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_executable(mesa_lighting_test mesa_lighting_test.cpp)
target_link_libraries(mesa_lighting_test PRIVATE lightlab::lighting PkgConfig::OSMESA
                      GTest::gtest_main lightlab_warnings)
gtest_discover_tests(mesa_lighting_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

add_executable(mesa_raster_test mesa_raster_test.cpp)
target_link_libraries(mesa_raster_test PRIVATE lightlab::render lightlab::image lightlab_test_scenes
                      PkgConfig::OSMESA GTest::gtest_main lightlab_warnings)
gtest_discover_tests(mesa_raster_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(mesa_phong_test mesa_phong_test.cpp)
target_link_libraries(mesa_phong_test PRIVATE lightlab::render lightlab::image lightlab_test_scenes
                      PkgConfig::OSMESA GTest::gtest_main lightlab_warnings)
gtest_discover_tests(mesa_phong_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
