# tools/chromocap: the command-line program (db build/info, colours, calibrate, simulate, track,
# evaluate, figure, ik, garment, export, body).
# The upper-body evaluation (ch. 6): shared by `chromocap body` and its tests.
add_library(chromocap_body_eval STATIC body_evaluation.cpp)
add_library(chromocap::body_eval ALIAS chromocap_body_eval)
target_include_directories(chromocap_body_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_body_eval PUBLIC chromocap::session chromocap::sim chromocap::core PRIVATE chromocap::warnings)

add_executable(chromocap
  main.cpp
  body_command.cpp
  calibrate_command.cpp
  calibrate_hand.cpp
  calibrate_simulate.cpp
  colours_command.cpp
  colours_fit.cpp
  colours_capture.cpp
  db_command.cpp
  evaluate_breakdown.cpp
  evaluate_command.cpp
  evaluate_two_hands.cpp
  evaluate_stereo.cpp
  figure_command.cpp
  ik_command.cpp
  export_command.cpp
  garment_command.cpp
  garment_study_command.cpp
  garment_twin_command.cpp
  simulate_command.cpp
  track_command.cpp)
target_link_libraries(chromocap PRIVATE chromocap::body_eval chromocap::session chromocap::tracker_options chromocap::video chromocap::calib chromocap::dbbuild chromocap::garment chromocap::export chromocap::platform
  CLI11::CLI11 nlohmann_json::nlohmann_json chromocap::warnings)
