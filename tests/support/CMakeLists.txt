# Test-only support shared by several test directories.
# An OBJECT library, so the replacement operators are always linked in.
add_library(chromocap_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(chromocap_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_allocation_counter PRIVATE chromocap::warnings)
