# core/lookup: brute-force k-NN over the pose database (§4.1.3) and the Eq. 4.1 blend (§4.1.4).
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/neighbour_selector.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/brute_force_lookup.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/blend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hamming_lookup.cpp)
