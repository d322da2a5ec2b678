# tests/core/codes: §4.2 code features and the Hamming lookup.
chromocap_add_test(NAME code_features_test SOURCES code_features_test.cpp LIBS chromocap::core LABELS core)
chromocap_add_test(NAME hamming_lookup_test SOURCES hamming_lookup_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
# White-box: the re-rank's private representation (core/src/codes) against tinyDivergence.
chromocap_add_test(NAME colour_masks_test SOURCES colour_masks_test.cpp LIBS chromocap::core LABELS core)
target_include_directories(colour_masks_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
