# chromocap::platform — Linux adapters that implement core/include/chromocap/io.h and the
# file services the tools need (mmap, atomic writes, images). Backends whose library is
# missing are left out and report so when asked for (see cmake/config.h.in).
add_library(chromocap_platform STATIC)
add_library(chromocap::platform ALIAS chromocap_platform)
target_include_directories(chromocap_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(chromocap_platform PUBLIC chromocap::core PRIVATE chromocap::warnings)

add_subdirectory(files)
add_subdirectory(output)
add_subdirectory(capture)
add_subdirectory(system)
