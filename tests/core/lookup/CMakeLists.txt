# tests/core/lookup
chromocap_add_test(NAME lookup_test SOURCES lookup_test.cpp LIBS chromocap::core LABELS core)
chromocap_add_test(NAME lookup_alloc_test SOURCES lookup_alloc_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
chromocap_add_test(NAME temporal_blend_test SOURCES temporal_blend_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
