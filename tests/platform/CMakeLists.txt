# tests/platform
add_subdirectory(output)
add_subdirectory(files)
add_subdirectory(capture)
