# lightlab: the command-line tool. Each subcommand lives in <name>_command.cpp and registers
# through command.h. The built-in default state is examples/lighting/default.json, embedded at
# configure time (file(READ) + configure_file), so the example file is the one source of truth.
set(default_state_json ${PROJECT_SOURCE_DIR}/examples/lighting/default.json)
file(READ ${default_state_json} LIGHTLAB_DEFAULT_STATE_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_state_json})
configure_file(default_state.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_state.h @ONLY)

add_executable(lightlab main.cpp shade_command.cpp shade_report.cpp scene_source.cpp sheet.cpp
                        options.cpp output.cpp
                        render_command.cpp compare_command.cpp materials_command.cpp
                        info_command.cpp profile_command.cpp code_command.cpp)
target_include_directories(lightlab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                            ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(lightlab PRIVATE LIGHTLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(lightlab PRIVATE lightlab::scene lightlab::lighting lightlab::render
                                       lightlab::gpu lightlab::trace lightlab::global lightlab::codegen lightlab::image lightlab::geometry
                                       CLI11::CLI11 fmt::fmt
                                       nlohmann_json::nlohmann_json lightlab_warnings)
