# core/lookup: brute-force k-NN over the pose database (§4.1.3), the Eq. 4.1 blend (§4.1.4) and
# its weights re-weighted by the previous frame's pose (§4.3.1, temporal_blend.h).
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/neighbour_selector.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/brute_force_lookup.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/blend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/temporal_blend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hamming_lookup.cpp)
