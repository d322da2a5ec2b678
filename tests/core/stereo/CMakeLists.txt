# tests/core/stereo: two cameras on one hand (§8.2.1): the rig and the two-view IK. The stereo
# tracker end to end is in tests/tools/stereo.
chromocap_add_test(NAME stereo_rig_test SOURCES stereo_rig_test.cpp LIBS chromocap::core LABELS core)
chromocap_add_test(NAME stereo_ik_test SOURCES stereo_ik_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_include_directories(stereo_ik_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/ik)
target_compile_options(stereo_ik_test PRIVATE -ffp-contract=off)
