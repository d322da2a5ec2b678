# tests/tools/demo: the demo's video file (tools/common/video_file.h), read back with OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core videoio)
chromocap_add_test(NAME video_file_test SOURCES video_file_test.cpp
  LIBS chromocap::video ${OpenCV_LIBS} LABELS tools)
target_include_directories(video_file_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
