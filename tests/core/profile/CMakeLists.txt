# tests/core/profile
chromocap_add_test(NAME profile_test SOURCES profile_test.cpp LIBS chromocap::core LABELS core)
