# tests/tools
add_subdirectory(poses)
