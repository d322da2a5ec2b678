# tests/core/vision
foreach(name colour_model colour_classifier mean_shift_crop tiny_normalise distance_field
             tiny_distance vision_golden vision_no_alloc white_balance)
  chromocap_add_test(NAME ${name}_test SOURCES ${name}_test.cpp LIBS chromocap::core LABELS core)
endforeach()
target_link_libraries(vision_no_alloc_test PRIVATE chromocap_allocation_counter)
