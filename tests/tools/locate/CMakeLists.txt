# §5.1 localisation on simulated frames of the built-in sequences.
chromocap_add_test(NAME locate_simulated_test SOURCES locate_simulated_test.cpp
  LIBS chromocap::sim LABELS tools)
