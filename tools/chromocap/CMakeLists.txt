# tools/chromocap: the command-line program (db build/info, colours, calibrate, simulate, track,
# evaluate, figure, ik, garment, export).
add_executable(chromocap
  main.cpp
  calibrate_command.cpp
  calibrate_hand.cpp
  calibrate_simulate.cpp
  colours_command.cpp
  colours_fit.cpp
  colours_capture.cpp
  db_command.cpp
  evaluate_command.cpp
  evaluate_stereo.cpp
  figure_command.cpp
  ik_command.cpp
  export_command.cpp
  garment_command.cpp
  garment_study_command.cpp
  simulate_command.cpp
  track_command.cpp)
target_link_libraries(chromocap PRIVATE chromocap::session chromocap::video chromocap::calib chromocap::dbbuild chromocap::garment chromocap::export chromocap::platform
  CLI11::CLI11 nlohmann_json::nlohmann_json chromocap::warnings)
