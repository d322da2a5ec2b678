# tests/core/tracker: the tracker's private stages (core/src/tracker), tested through their
# headers; Tracker::track() end to end is in tests/tools/tracking.
chromocap_add_test(NAME pose_render_test SOURCES pose_render_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(pose_render_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
chromocap_add_test(NAME silhouette_gate_test SOURCES silhouette_gate_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(silhouette_gate_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
chromocap_add_test(NAME rotation_search_test SOURCES rotation_search_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(rotation_search_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
chromocap_add_test(NAME blend_stage_test SOURCES blend_stage_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(blend_stage_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
chromocap_add_test(NAME touch_cut_test SOURCES touch_cut_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(touch_cut_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
chromocap_add_test(NAME background_stage_test SOURCES background_stage_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(background_stage_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
chromocap_add_test(NAME hypothesis_stage_test SOURCES hypothesis_stage_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(hypothesis_stage_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
chromocap_add_test(NAME detached_cut_test SOURCES detached_cut_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(detached_cut_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
