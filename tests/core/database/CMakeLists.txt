# tests/core/database
chromocap_add_test(NAME database_roundtrip_test SOURCES database_roundtrip_test.cpp
  LIBS chromocap::core LABELS core)
chromocap_add_test(NAME database_refusal_test SOURCES database_refusal_test.cpp
  LIBS chromocap::core LABELS core)
