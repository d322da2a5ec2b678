# tests/core/colour: the per-frame colour stages (§5.3.1 region classification with recovery,
# §5.3.3 pose-assisted classification, §5.3.5 white balance for the next frame).
foreach(name colour_region pose_assisted white_balance_tracker colour_no_alloc colour_golden)
  chromocap_add_test(NAME ${name}_test SOURCES ${name}_test.cpp LIBS chromocap::core LABELS core)
endforeach()
target_link_libraries(colour_no_alloc_test PRIVATE chromocap_allocation_counter)
