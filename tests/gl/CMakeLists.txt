# The proof of liblightlab-gl: every program in programs/ (and every example in examples/gl) is
# plain C99 built twice, <name>_mesa against Mesa (OSMesa, GLU, freeglut) and <name>_lightlab
# against lightlab::gl (when that target exists); gl_programs_test runs both and compares their
# images (lightlab::image's compareImages) and logged values (glGet results, glGetError codes).
if(NOT LIGHTLAB_MESA_TESTS)
  return()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GLPROG_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLPROG_GLU REQUIRED IMPORTED_TARGET glu)
pkg_check_modules(GLPROG_STB REQUIRED IMPORTED_TARGET stb)
# freeglut (Debian freeglut3-dev / libglut-dev): linked directly, not through glut.pc, whose
# cflags carry -DFREEGLUT_STATIC.
find_library(GLPROG_GLUT NAMES glut REQUIRED)
# freeglut's solids need glutInit, and glutInit an X display: the driver starts an Xvfb for the
# Mesa side of the programs that draw GLUT solids, and skips them when there is none.
find_program(GLPROG_XVFB Xvfb)
if(NOT GLPROG_XVFB)
  message(STATUS "tests/gl: no Xvfb (Debian xvfb): the GLUT programs' tests will be skipped")
endif()

option(LIGHTLAB_GL_PROGRAMS_LIGHTLAB
       "Build tests/gl's programs against liblightlab-gl too (when the lightlab_gl target exists)" ON)
if(TARGET lightlab_gl AND LIGHTLAB_GL_PROGRAMS_LIGHTLAB)
  set(GLPROG_LIGHTLAB ON)
else()
  set(GLPROG_LIGHTLAB OFF)
endif()

set(GLPROG_C_FLAGS -Wall -Wextra -Werror -pedantic)

# The harness, compiled once: plain, and with glutInit for the Mesa build of GLUT programs. Its
# gl* and OSMesa* references resolve in each program's link, against Mesa or liblightlab-gl.
foreach(variant plain freeglut)
  add_library(gl_harness_${variant} STATIC harness.c)
  set_target_properties(gl_harness_${variant} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                          C_EXTENSIONS OFF)
  target_compile_options(gl_harness_${variant} PRIVATE ${GLPROG_C_FLAGS})
  target_include_directories(gl_harness_${variant} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(gl_harness_${variant} PRIVATE PkgConfig::GLPROG_STB)
endforeach()
target_compile_definitions(gl_harness_freeglut PRIVATE HARNESS_FREEGLUT=1)
set(GLPROG_ENTRIES "")
set(GLPROG_TARGETS "")
set(GLPROG_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/examples/gl)

# The Red Book's programs (issue 28): ../shared/redbook beside the project (never copied or
# edited; LIGHTLAB_REDBOOK_DIR elsewhere). They run in glut_osmesa.c, a GLUT of the tests' own.
set(LIGHTLAB_REDBOOK_DIR "${PROJECT_SOURCE_DIR}/../shared/redbook"
    CACHE PATH "The OpenGL Programming Guide's programs (tests/gl runs them)")
if(EXISTS "${LIGHTLAB_REDBOOK_DIR}/light.c")
  set(GLPROG_REDBOOK ON)
else()
  set(GLPROG_REDBOOK OFF)
  message(STATUS "tests/gl: no Red Book programs in ${LIGHTLAB_REDBOOK_DIR}: not tested")
endif()

# gl_program(<name> [GLUT] [EXAMPLE] [REDBOOK] [EVENTS <event>...] [TOLERANCE <levels>]
#            [MIN_EXACT <fraction>] [MAX_OVER <pixels>] [REASON <text>])
# GLUT: draws GLUT solids. EXAMPLE: the source is examples/gl/<name>.c (writes <name>.png into
# the directory argv[1]) rather than programs/<name>.c (the harness). REDBOOK: the source is the
# Red Book's <name>.c, run by glut_osmesa.c with EVENTS (its syntax there; one argument each).
# TOLERANCE, MIN_EXACT and MAX_OVER relax the image comparison (defaults 1, 0.999, 0): REASON
# says why.
function(gl_program name)
  # EVENTS takes one argument per event (a CMake list: the ';' the GLUT parses between events).
  cmake_parse_arguments(P "GLUT;EXAMPLE;REDBOOK" "TOLERANCE;MIN_EXACT;MAX_OVER;REASON" "EVENTS"
                        ${ARGN})
  if(P_REDBOOK AND NOT GLPROG_REDBOOK)
    return()
  endif()
  if(NOT DEFINED P_TOLERANCE)
    set(P_TOLERANCE 1)
  endif()
  if(NOT DEFINED P_MIN_EXACT)
    set(P_MIN_EXACT 0.999)
  endif()
  if(NOT DEFINED P_MAX_OVER)
    set(P_MAX_OVER 0)
  endif()
  set(redbook false)
  if(P_REDBOOK)
    set(sources ${LIGHTLAB_REDBOOK_DIR}/${name}.c glut_osmesa.c)
    set(P_SOURCE ${name})
    set(name redbook_${name})  # the tests' names: Programs/GlPrograms.MesaAndLightlabAgree/redbook_*
    set(example false)
    set(redbook true)
    set(P_GLUT ON)  # freeglut's solids on the Mesa side: its glutInit, an X display
  elseif(P_EXAMPLE)
    set(sources ${GLPROG_EXAMPLES_DIR}/${name}.c)
    set(example true)
  else()
    set(sources programs/${name}.c)
    set(example false)
  endif()
  if(P_GLUT)
    set(glut true)
  else()
    set(glut false)
  endif()
  foreach(side mesa lightlab)
    if(side STREQUAL "lightlab" AND NOT GLPROG_LIGHTLAB)
      continue()
    endif()
    set(t gl_${name}_${side})
    add_executable(${t} ${sources})
    set_target_properties(${t} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                          OUTPUT_NAME ${name}_${side})
    if(P_REDBOOK)
      # The book's 1997 C, as it is: its own warnings are not ours (glut_osmesa.c is held to
      # GLPROG_C_FLAGS in gl_glut_osmesa_check).
      set_target_properties(${t} PROPERTIES C_EXTENSIONS ON)
      target_compile_options(${t} PRIVATE -w)
      if(LIGHTLAB_SANITIZE)
        # Not the book's own bugs (tess.c's combine callback writes 6 doubles into 3): the
        # sanitizers check liblightlab-gl and glut_osmesa.c, not the 1997 programs.
        set_source_files_properties(${LIGHTLAB_REDBOOK_DIR}/${P_SOURCE}.c PROPERTIES
                                    COMPILE_OPTIONS -fno-sanitize=all)
      endif()
      target_link_libraries(${t} PRIVATE ${CMAKE_DL_LIBS})
      if(side STREQUAL "mesa")
        target_compile_definitions(${t} PRIVATE GLUT_OSMESA_FREEGLUT=1)
      endif()
    else()
      target_compile_options(${t} PRIVATE ${GLPROG_C_FLAGS})
    endif()
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${GLPROG_EXAMPLES_DIR})
    if(P_REDBOOK)
      # the GLUT is glut_osmesa.c; GLU is Mesa's on both sides (it calls only GL)
      target_link_libraries(${t} PRIVATE PkgConfig::GLPROG_GLU)
    elseif(NOT P_EXAMPLE)
      if(P_GLUT AND side STREQUAL "mesa")
        target_link_libraries(${t} PRIVATE gl_harness_freeglut)
      else()
        target_link_libraries(${t} PRIVATE gl_harness_plain)
      endif()
    endif()
    if(side STREQUAL "mesa")
      # OSMesa first: libGLU and libglut reach GL through GLVND's libGL/libOpenGL, and the
      # first library in the global lookup order that defines a gl* symbol is the one called.
      target_link_libraries(${t} PRIVATE PkgConfig::GLPROG_OSMESA PkgConfig::GLPROG_GLU)
      if(P_GLUT)
        if(NOT P_REDBOOK)
          target_compile_definitions(${t} PRIVATE HARNESS_FREEGLUT=1)
        endif()
        target_link_libraries(${t} PRIVATE ${GLPROG_GLUT})
        if(LIGHTLAB_SANITIZE)  # keeps the GLX driver glutInit loads mapped (sanitize_glut.c)
          target_sources(${t} PRIVATE sanitize_glut.c)
          target_link_options(${t} PRIVATE -Wl,--wrap=glutInit)
        endif()
      endif()
    else()
      # An entry point liblightlab-gl lacks must fail this program's test, not the build: the
      # link leaves it unresolved and the dynamic linker names it when the program runs (exit
      # 127, "symbol lookup error"). The Mesa build links strictly, so typos still fail there.
      target_link_libraries(${t} PRIVATE lightlab::gl)
      target_link_options(${t} PRIVATE -Wl,--unresolved-symbols=ignore-all)
    endif()
    # Under LIGHTLAB_SANITIZE the programs are instrumented too: liblightlab-gl then needs the
    # sanitizer runtimes the executable brings.
    target_link_libraries(${t} PRIVATE PkgConfig::GLPROG_STB m lightlab_sanitize)
    list(APPEND GLPROG_TARGETS ${t})
  endforeach()
  set(GLPROG_TARGETS ${GLPROG_TARGETS} PARENT_SCOPE)
  set(GLPROG_ENTRIES
      "${GLPROG_ENTRIES}  {\"${name}\", ${example}, ${glut}, ${P_TOLERANCE}, ${P_MIN_EXACT}, ${P_MAX_OVER}, ${redbook}, \"${P_EVENTS}\"},\n"
      PARENT_SCOPE)
endfunction()

include(programs.cmake)
include(redbook.cmake)

# glut_osmesa.c held to the programs' warnings (the Red Book's builds compile it with -w).
add_library(gl_glut_osmesa_check OBJECT glut_osmesa.c)
set_target_properties(gl_glut_osmesa_check PROPERTIES C_STANDARD 99 C_EXTENSIONS ON)
target_compile_options(gl_glut_osmesa_check PRIVATE -Wall -Wextra -Werror)
target_compile_definitions(gl_glut_osmesa_check PRIVATE GLUT_OSMESA_FREEGLUT=1)
target_link_libraries(gl_glut_osmesa_check PRIVATE PkgConfig::GLPROG_STB)

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/gl_programs.inc.tmp "${GLPROG_ENTRIES}")
file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/gl_programs.inc.tmp
     ${CMAKE_CURRENT_BINARY_DIR}/gl_programs.inc ONLY_IF_DIFFERENT)

add_executable(gl_programs_test gl_programs_test.cpp)
target_include_directories(gl_programs_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(gl_programs_test PRIVATE lightlab::image GTest::gtest_main
                      lightlab_warnings)
if(GLPROG_LIGHTLAB)
  set(GLPROG_HAVE_LIGHTLAB 1)
else()
  set(GLPROG_HAVE_LIGHTLAB 0)
endif()
if(GLPROG_XVFB)
  set(GLPROG_XVFB_PATH ${GLPROG_XVFB})
else()
  set(GLPROG_XVFB_PATH "")
endif()
target_compile_definitions(gl_programs_test PRIVATE
  LIGHTLAB_GL_PROGRAMS_BIN="${CMAKE_CURRENT_BINARY_DIR}"
  LIGHTLAB_GL_HAVE_LIGHTLAB=${GLPROG_HAVE_LIGHTLAB}
  LIGHTLAB_GL_XVFB="${GLPROG_XVFB_PATH}")
add_dependencies(gl_programs_test ${GLPROG_TARGETS})
gtest_discover_tests(gl_programs_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
