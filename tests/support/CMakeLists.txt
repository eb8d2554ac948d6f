#Test support shared by tests and bench / : counting heap allocations(alloc_counter.h).
add_library(lightlab_alloc_counter STATIC alloc_counter.cpp)
    target_include_directories(lightlab_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
        target_link_libraries(lightlab_alloc_counter PRIVATE lightlab_warnings lightlab_sanitize)
