chromocap_add_test(NAME appliance_config_test SOURCES appliance_config_test.cpp
  LIBS chromocap_appliance LABELS firmware)
