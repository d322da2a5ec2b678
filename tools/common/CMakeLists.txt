# tools/common: what the command-line tool and the appliance share on the host — loading assets,
# the simulated frame source, evaluation measures and pictures.
add_library(chromocap_session STATIC
  assets.cpp
  ch4_markdown.cpp
  ch4_measure.cpp
  ch4_ranks.cpp
  ch4_report.cpp
  colour_calibration.cpp
  coverage.cpp
  hand_tile.cpp
  live_body_mode.cpp
  live_hand_modes.cpp
  live_outputs.cpp
  live_session.cpp
  live_sim_sources.cpp
  ik_training.cpp
  metrics.cpp
  overlay.cpp
  plot.cpp
  profile_file.cpp
  session.cpp
  sequence_run.cpp
  sim_source.cpp
  two_hand_run.cpp
  two_hand_session.cpp
  stereo_run.cpp)
add_library(chromocap::session ALIAS chromocap_session)
target_include_directories(chromocap_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Where the garments are looked up by default: the source tree's deploy/ for a build tree,
# /usr/share/chromocap in the packages (CMakePresets.json's deb-* presets).
set(CHROMOCAP_DATA_DIR "${PROJECT_SOURCE_DIR}/deploy" CACHE PATH "Default data directory (garments/)")
target_compile_definitions(chromocap_session PRIVATE
  CHROMOCAP_SOURCE_DATA_DIR="${CHROMOCAP_DATA_DIR}")
target_link_libraries(chromocap_session PUBLIC chromocap::core chromocap::sim chromocap::poses chromocap::dbbuild
  chromocap::platform PRIVATE chromocap::warnings)

# The tracker's command-line flags, shared by `chromocap evaluate` and bench/tracker_frame.
add_library(chromocap_tracker_options STATIC tracker_options.cpp)
add_library(chromocap::tracker_options ALIAS chromocap_tracker_options)
target_include_directories(chromocap_tracker_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_tracker_options PUBLIC chromocap::core CLI11::CLI11 PRIVATE chromocap::warnings)

# Video files of the demo's overlay (--overlay FILE.mp4): OpenCV's VideoWriter through FFmpeg,
# kept out of chromocap_session so that the session stays free of OpenCV.
# Without OpenCV (the deb-arm64 preset's sysroot has none) --overlay is an error that says so.
if(CHROMOCAP_WITH_CLI)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
else()
  find_package(OpenCV QUIET COMPONENTS core imgproc videoio)
endif()
if(OpenCV_FOUND)
  add_library(chromocap_video STATIC video_file.cpp)
  target_include_directories(chromocap_video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(chromocap_video PRIVATE ${OpenCV_LIBS})
else()
  add_library(chromocap_video STATIC video_file_unavailable.cpp)
endif()
add_library(chromocap::video ALIAS chromocap_video)
target_include_directories(chromocap_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_video PUBLIC chromocap::core PRIVATE chromocap::warnings)
