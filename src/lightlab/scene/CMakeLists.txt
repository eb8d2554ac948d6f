# The scene module. Two inputs are embedded at configure time (file(READ) + configure_file), so
# binaries need no data files: data/materials.csv (the material presets) and
# examples/scenes/default.json (defaultScene()).
set(materials_csv ${PROJECT_SOURCE_DIR}/data/materials.csv)
set(default_scene_json ${PROJECT_SOURCE_DIR}/examples/scenes/default.json)
file(READ ${materials_csv} LIGHTLAB_MATERIALS_CSV)
file(READ ${default_scene_json} LIGHTLAB_DEFAULT_SCENE_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${materials_csv}
                                                               ${default_scene_json})
configure_file(materials_csv.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/materials_csv.h @ONLY)
configure_file(default_scene.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scene.h @ONLY)

set(scene_sources camera_rays.cpp input_error.cpp input_file.cpp json_locations.cpp json_reader.cpp json_writer.cpp
                  light_world.cpp lighting_json.cpp materials.cpp scene.cpp scene_json.cpp
                  scene_json_save.cpp
                  scene_overrides.cpp warnings.cpp)
# Model import (Assimp) is optional: without it, "model" objects report that it is unavailable.
set(have_model_import 0)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/model_import.cpp)
  find_package(assimp QUIET)
  if(assimp_FOUND)
    list(APPEND scene_sources child_process.cpp model_import.cpp ply_header.cpp)
    set(have_model_import 1)
  endif()
endif()

set(scene_tests json_locations_test.cpp lighting_json_test.cpp materials_test.cpp
                scene_json_test.cpp)
if(have_model_import AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/model_import_test.cpp)
  list(APPEND scene_tests child_process_test.cpp model_import_test.cpp)
endif()

lightlab_add_module(scene
  SOURCES ${scene_sources}
  DEPS lightlab::fixed lightlab::lighting lightlab::geometry lightlab::image nlohmann_json::nlohmann_json
       fmt::fmt
  TESTS ${scene_tests})
target_include_directories(lightlab_scene PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(lightlab_scene PRIVATE LIGHTLAB_HAVE_MODEL_IMPORT=${have_model_import})
if(have_model_import)
  target_link_libraries(lightlab_scene PRIVATE assimp::assimp)
endif()
# An installed lightlab::scene (static) brings its Assimp link: lightlabConfig.cmake finds it.
set_property(GLOBAL PROPERTY LIGHTLAB_HAVE_MODEL_IMPORT ${have_model_import})
if(LIGHTLAB_BUILD_TESTS)
  target_compile_definitions(scene_test PRIVATE
    LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    LIGHTLAB_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
    LIGHTLAB_HAVE_MODEL_IMPORT=${have_model_import})
endif()
