# core/hand: the hand model (skeleton, limits, FK, glove mesh), the garment file and pose math.
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/skeleton.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/glove_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hand_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose_math.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/garment_parse.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/garment_format.cpp)
