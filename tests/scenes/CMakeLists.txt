# The differential test scenes shared by the Mesa tests and gpu_test (plain data builders).
add_library(lightlab_test_scenes STATIC differential_scenes.cpp)
target_include_directories(lightlab_test_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_test_scenes PUBLIC lightlab::scene PRIVATE lightlab_warnings)
