chromocap_add_test(NAME camera_test SOURCES camera_test.cpp LIBS chromocap::core LABELS core)
chromocap_add_test(NAME rasterizer_test SOURCES rasterizer_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
