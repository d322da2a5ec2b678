# tests/tools
add_subdirectory(sim)
add_subdirectory(poses)
add_subdirectory(tracking)
add_subdirectory(codes)
add_subdirectory(figures)
add_subdirectory(calib)
