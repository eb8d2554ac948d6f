# layers_test: every module's includes point down the layers (docs/architecture.md).
add_test(NAME layers_test
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src/lightlab
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
