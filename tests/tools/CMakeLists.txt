# tests/tools
add_subdirectory(sim)
add_subdirectory(poses)
