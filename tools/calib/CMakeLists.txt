# tools/calib: camera calibration with OpenCV (§6.1.1): chessboard and ChArUco boards,
# intrinsics + distortion, stereo extrinsics, the desk plane (ArUco markers or four points),
# and a renderer of planar targets seen through a known camera (tests, docs figures).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
add_library(chromocap_calib STATIC
  board.cpp
  board_capture.cpp
  chroma_histogram.cpp
  colour_fit.cpp
  peak_alignment.cpp
  uniformity_locator.cpp
  camera_calibration.cpp
  cv_convert.cpp
  desk_plane.cpp
  planar_render.cpp
  stereo_calibration.cpp
  flat_hand_ik.cpp
  hand_size.cpp)
add_library(chromocap::calib ALIAS chromocap_calib)
target_include_directories(chromocap_calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(chromocap_calib SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(chromocap_calib PUBLIC chromocap::core ${OpenCV_LIBS} PRIVATE chromocap::warnings)
