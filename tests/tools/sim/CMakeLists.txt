chromocap_add_test(NAME frame_simulator_test SOURCES frame_simulator_test.cpp
  LIBS chromocap::sim chromocap::platform LABELS tools)
chromocap_add_test(NAME distractors_test SOURCES distractors_test.cpp
  LIBS chromocap::sim LABELS tools)
