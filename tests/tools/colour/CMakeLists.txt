chromocap_add_test(NAME colour_sim_test SOURCES colour_sim_test.cpp LIBS chromocap::sim LABELS tools)
