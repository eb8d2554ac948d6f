# lightlab_add_module(name SOURCES ... DEPS ... TESTS ...)
# One static library per module (lightlab::<name>), include root at src/, and one test binary
# (<name>_test) built from the TESTS sources, registered with CTest.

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
  target_include_directories(lightlab_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(lightlab_${name} PUBLIC ${M_DEPS} lightlab_sanitize
                        PRIVATE lightlab_warnings)
  if(M_TESTS)
    add_executable(${name}_test ${M_TESTS})
    target_link_libraries(${name}_test PRIVATE lightlab_${name} ${M_TEST_DEPS} GTest::gtest_main
                          GTest::gmock lightlab_warnings)
    gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
