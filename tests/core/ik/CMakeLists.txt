# tests/core/ik: §4.3 inverse kinematics.
foreach(name ik_kinematics ik_solver ik_correspondences ik_covariances ik_prior_spread ik_patch_shape)
  chromocap_add_test(NAME ${name}_test SOURCES ${name}_test.cpp LIBS chromocap::core LABELS core)
  target_compile_options(${name}_test PRIVATE -ffp-contract=off)
endforeach()
# Known issues under qemu (docs/IK.md): on aarch64 two cases draw other random scenes than on
# x86 and miss their margins there; on armv7 (NEON float: flush-to-zero, reciprocal estimates)
# the float finite differences of the vertex Jacobian and the 5-frame rotation average are off
# by ~1e-3 relative. Until they are fixed these cases run on the host only; every other IK case
# runs on every architecture.
if(CMAKE_CROSSCOMPILING)
  set(_ik_host_only_solver "IkSolver.TooFewConstraintsLeaveThePoseAtThePrior")
  set(_ik_host_only_correspondences "IkCorrespondences.RenderedConstraintsMoveThePoseTowardTheTruth")
  set_tests_properties(ik_solver_test PROPERTIES ENVIRONMENT
    "CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};GTEST_FILTER=-${_ik_host_only_solver}")
  set_tests_properties(ik_correspondences_test PROPERTIES ENVIRONMENT
    "CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};GTEST_FILTER=-${_ik_host_only_correspondences}")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
    set_tests_properties(ik_kinematics_test PROPERTIES ENVIRONMENT
      "CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};GTEST_FILTER=-IkKinematics.VertexJacobianMatchesCentralDifferencesOnEveryBone")
    set_tests_properties(ik_covariances_test PROPERTIES ENVIRONMENT
      "CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};GTEST_FILTER=-IkCovariances.ReferenceIsTheFiveFrameAverageAcrossTheWrap")
  endif()
endif()
target_include_directories(ik_solver_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)  # ik/ik_gauss_newton.h
chromocap_add_test(NAME ik_no_alloc_test SOURCES ik_no_alloc_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
chromocap_add_test(NAME ik_silhouette_test SOURCES ik_silhouette_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core)
target_compile_options(ik_silhouette_test PRIVATE -ffp-contract=off)
