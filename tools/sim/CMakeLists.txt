# tools/sim — the photometric frame simulator (host-side): the posed glove rendered into an RGB
# frame with lights, noise, motion blur, backgrounds, distractors and occluders, plus ground truth.
add_library(chromocap_sim STATIC
  backgrounds.cpp
  colour_space.cpp
  distractors.cpp
  frame_simulator.cpp
  image_formation.cpp
  body_sequences.cpp
  body_simulator.cpp
  painter.cpp
  simulation_config.cpp
  stereo_simulator.cpp
  two_hand_simulator.cpp)
add_library(chromocap::sim ALIAS chromocap_sim)
target_include_directories(chromocap_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(chromocap_sim PUBLIC chromocap::core chromocap::poses PRIVATE chromocap::warnings)

# A look at the simulator: one frame per background kind as PNG, with timings.
add_executable(chromocap-sim-preview sim_preview.cpp)
target_link_libraries(chromocap-sim-preview PRIVATE chromocap::sim chromocap::platform chromocap::warnings)

if(CHROMOCAP_BUILD_BENCH)
  add_executable(chromocap-render-bench render_bench.cpp)
  target_link_libraries(chromocap-render-bench PRIVATE chromocap::sim benchmark::benchmark chromocap::warnings)
endif()
