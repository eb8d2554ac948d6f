lightlab_add_module(scene
  SOURCES input_error.cpp json_locations.cpp json_reader.cpp json_writer.cpp lighting_json.cpp
          scene.cpp
  DEPS lightlab::lighting lightlab::geometry nlohmann_json::nlohmann_json fmt::fmt
  TESTS json_locations_test.cpp lighting_json_test.cpp)
target_compile_definitions(scene_test PRIVATE
  LIGHTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
