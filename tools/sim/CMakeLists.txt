# tools/sim — the photometric frame simulator (host-side): the posed glove rendered into an RGB
# frame with lights, noise, motion blur, backgrounds, distractors and occluders, plus ground truth.
add_library(chromocap_sim STATIC
  backgrounds.cpp
  colour_space.cpp
  distractors.cpp
  frame_simulator.cpp
  painter.cpp)
add_library(chromocap::sim ALIAS chromocap_sim)
target_include_directories(chromocap_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(chromocap_sim PUBLIC chromocap::core PRIVATE chromocap::warnings)
if(TARGET chromocap::poses)
  target_link_libraries(chromocap_sim PUBLIC chromocap::poses)
endif()
