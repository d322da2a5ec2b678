# tests/core/database
chromocap_add_test(NAME database_roundtrip_test SOURCES database_roundtrip_test.cpp
  LIBS chromocap::core LABELS core)
chromocap_add_test(NAME database_refusal_test SOURCES database_refusal_test.cpp
  LIBS chromocap::core LABELS core)
chromocap_add_test(NAME tiny_runs_test SOURCES tiny_runs_test.cpp
  LIBS chromocap::core LABELS core)
# White-box: the private run-length codec (core/src/database).
target_include_directories(tiny_runs_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
