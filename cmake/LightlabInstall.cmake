# cmake --install: the C++ library (one static archive per module, exported as lightlab::<module>,
# and lightlab::lightlab for all of them), liblightlab-gl (shared, lightlab::gl, lightlab-gl.pc),
# the public headers under include/lightlab/ (not those private to their module), the lightlab
# and lightlab-studio programs, and lightlabConfig.cmake + lightlabConfigVersion.cmake for
# find_package(lightlab).
#
# The modules are static: lightlab and lightlab-studio contain them and need no RPATH;
# liblightlab-gl links only system libraries. A consumer of the static modules links their
# dependencies, which lightlabConfig.cmake finds (find_dependency) and the exported targets name.
include(CMakePackageConfigHelpers)

set(LIGHTLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lightlab)
get_property(lightlab_modules GLOBAL PROPERTY LIGHTLAB_MODULES)
get_property(LIGHTLAB_HAVE_MODEL_IMPORT GLOBAL PROPERTY LIGHTLAB_HAVE_MODEL_IMPORT)

install(TARGETS ${lightlab_modules} lightlab_all lightlab_gl
        EXPORT lightlabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(program lightlab lightlab-studio)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

# The public headers: every module's but the tests' helpers and the headers private to their
# module — those whose leading comment says "Private to <module>/" (raster/frame.h, the stages'
# headers, codegen/writer.h, ...; tests/install checks that none is installed and that every
# installed header includes only installed ones). Of gl/, only the extension header (the rest is
# liblightlab-gl's C++ inside, whose symbols it does not export). Programs using liblightlab-gl
# include the system's GL/gl.h and GL/osmesa.h.
file(GLOB_RECURSE lightlab_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/src
     ${PROJECT_SOURCE_DIR}/src/lightlab/*.h)
foreach(header IN LISTS lightlab_headers)
  if(header MATCHES "(_test|test_support)\\.h$|/test_[^/]*\\.h$|^lightlab/gl/")
    continue()
  endif()
  file(READ ${PROJECT_SOURCE_DIR}/src/${header} text LIMIT 4096)
  string(REGEX MATCH "^(//[^\n]*\n)+" lead "${text}")
  string(TOLOWER "${lead}" lead)
  if(lead MATCHES "private to [a-z_]+/")
    continue()
  endif()
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/src/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir})
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/src/lightlab/gl/glext_lightlab.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lightlab/gl)

install(EXPORT lightlabTargets NAMESPACE lightlab:: DESTINATION ${LIGHTLAB_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/lightlabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/lightlabConfig.cmake
                              INSTALL_DESTINATION ${LIGHTLAB_CMAKE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lightlabConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lightlabConfig.cmake
              ${PROJECT_BINARY_DIR}/lightlabConfigVersion.cmake
        DESTINATION ${LIGHTLAB_CMAKE_DIR})

# lightlab-gl.pc finds its prefix from its own place (${pcfiledir}), so the file is right for
# any --prefix or DESTDIR given at install time.
file(RELATIVE_PATH LIGHTLAB_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" LIGHTLAB_PC_TO_PREFIX "${LIGHTLAB_PC_TO_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/lightlab-gl.pc.in ${PROJECT_BINARY_DIR}/lightlab-gl.pc
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/lightlab-gl.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
