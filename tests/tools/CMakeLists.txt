# tests/tools
add_subdirectory(sim)
add_subdirectory(colour)
add_subdirectory(poses)
add_subdirectory(tracking)
add_subdirectory(locate)
add_subdirectory(codes)
add_subdirectory(figures)
