# tests/core/codes: §4.2 code features and the Hamming lookup.
chromocap_add_test(NAME code_features_test SOURCES code_features_test.cpp LIBS chromocap::core LABELS core)
chromocap_add_test(NAME hamming_lookup_test SOURCES hamming_lookup_test.cpp LIBS chromocap::core LABELS core)
