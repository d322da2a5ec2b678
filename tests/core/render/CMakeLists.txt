chromocap_add_test(NAME camera_test SOURCES camera_test.cpp LIBS chromocap::core LABELS core)
