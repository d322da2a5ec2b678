# tools/poses: the pose library (ASL alphabet, digits, gestures) and the test sequences.
add_library(chromocap_poses STATIC pose_library.cpp sequence.cpp sequence_keys.cpp pose_file.cpp
  two_hand_sequence.cpp)
add_library(chromocap::poses ALIAS chromocap_poses)
target_include_directories(chromocap_poses PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_poses PUBLIC chromocap::core PRIVATE chromocap::warnings)
