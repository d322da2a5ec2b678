target_sources(chromocap_platform PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/png_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mapped_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sigbus_guard.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file.cpp)
target_link_libraries(chromocap_platform PRIVATE PNG::PNG)
