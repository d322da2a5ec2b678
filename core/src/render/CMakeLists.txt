target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/camera.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rasterizer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/id_maps.cpp)
