# tests/core/locate: §5.1 histogram localisation and the background model.
foreach(name histogram_locator locator_config background_model)
  chromocap_add_test(NAME ${name}_test SOURCES ${name}_test.cpp LIBS chromocap::core LABELS core)
endforeach()
chromocap_add_test(NAME locate_golden_test SOURCES locate_golden_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
