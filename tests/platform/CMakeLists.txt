# tests/platform
add_subdirectory(files)
