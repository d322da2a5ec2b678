# tests/core/ik: §4.3 inverse kinematics.
foreach(name ik_kinematics ik_solver ik_correspondences ik_covariances)
  chromocap_add_test(NAME ${name}_test SOURCES ${name}_test.cpp LIBS chromocap::core LABELS core)
endforeach()
chromocap_add_test(NAME ik_no_alloc_test SOURCES ik_no_alloc_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
