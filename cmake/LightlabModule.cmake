# lightlab_add_module(name SOURCES ... DEPS ... TESTS ...)
# One static library per module (lightlab::<name>), include root at src/, and one test binary
# (<name>_test) built from the TESTS sources, registered with CTest (when LIGHTLAB_BUILD_TESTS).
# The module joins the global property LIGHTLAB_MODULES: cmake/LightlabInstall.cmake installs and
# exports each as lightlab::<name>, headers under include/ (the same include root).

add_library(lightlab_warnings INTERFACE)
target_compile_options(lightlab_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wimplicit-fallthrough)
if(LIGHTLAB_WERROR)
  target_compile_options(lightlab_warnings INTERFACE -Werror)
endif()

add_library(lightlab_sanitize INTERFACE)
if(LIGHTLAB_SANITIZE)
  target_compile_options(lightlab_sanitize INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(lightlab_sanitize INTERFACE -fsanitize=address,undefined)
endif()

function(lightlab_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;TESTS;TEST_DEPS" ${ARGN})
  add_library(lightlab_${name} STATIC ${M_SOURCES})
  add_library(lightlab::${name} ALIAS lightlab_${name})
  set_target_properties(lightlab_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY LIGHTLAB_MODULES lightlab_${name})
  target_compile_features(lightlab_${name} PUBLIC cxx_std_20)  # the headers are C++20
  target_include_directories(lightlab_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # The warnings and sanitizer flags are this build's, not an installed package's.
  target_link_libraries(lightlab_${name} PUBLIC ${M_DEPS} $<BUILD_INTERFACE:lightlab_sanitize>
                        PRIVATE $<BUILD_INTERFACE:lightlab_warnings>)
  if(M_TESTS AND LIGHTLAB_BUILD_TESTS)
    add_executable(${name}_test ${M_TESTS})
    target_link_libraries(${name}_test PRIVATE lightlab_${name} ${M_TEST_DEPS} GTest::gtest_main
                          GTest::gmock lightlab_warnings)
    gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
