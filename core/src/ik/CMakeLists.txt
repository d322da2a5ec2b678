# core/ik: §4.3 / §4.3.1 pose refinement by inverse kinematics: correspondences between the
# predicted render and the observed patch-id map, the Gauss-Newton solver with prior and
# temporal terms, and the covariances R, Q, P (learning, defaults, text format).
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_correspondences.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_covariances.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_covariances_text.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_patch_shape.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_prior_spread.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_silhouette.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_solver.cpp)
# As in core/vision: no fused multiply-add contraction, so the solver rounds the same on x86
# (no FMA in the baseline) and on aarch64/armhf (FMA by default), and its tests' thresholds hold
# on every architecture.
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_correspondences.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ik_kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_silhouette.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_solver.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ik_covariances.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_patch_shape.cpp
  TARGET_DIRECTORY chromocap_core PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
