# tests/tools/poses
chromocap_add_test(NAME pose_library_test SOURCES pose_library_test.cpp
  LIBS chromocap::poses LABELS tools)
chromocap_add_test(NAME sequence_test SOURCES sequence_test.cpp
  LIBS chromocap::poses LABELS tools)
chromocap_add_test(NAME pose_file_test SOURCES pose_file_test.cpp
  LIBS chromocap::poses LABELS tools)
