# core/stereo: two cameras on one hand (§8.2.1): the rig's pose transforms, two-view IK (§4.3
# with both views' constraints) and the stereo tracker over two single-view trackers.
set(_stereo_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/stereo_rig.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/two_view_kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stereo_ik_solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stereo_tracker.cpp)
target_sources(chromocap_core PRIVATE ${_stereo_sources})
# As core/ik: no fused multiply-add contraction, so the solve rounds alike on every architecture.
set_source_files_properties(${_stereo_sources} TARGET_DIRECTORY chromocap_core
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
