# core/codes: §4.2 code features (distance-field stumps) and the bit-parallel exact re-rank.
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/code_features.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/colour_masks.cpp)
