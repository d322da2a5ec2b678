# core/colour: the per-frame colour stages around the tracker's pose (§5.3.3 pose-assisted
# classification and its labelled distance transform, §5.3.1/§5.3.5 white balance tracking).
set(colour_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/labelled_distance.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose_assisted_classifier.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/white_balance_tracker.cpp)
target_sources(chromocap_core PRIVATE ${colour_sources})
# As in core/vision: no fused multiply-add, so the few float steps (table builds, fixed-point
# conversions) round the same on x86, aarch64 and armhf.
set_source_files_properties(${colour_sources} TARGET_DIRECTORY chromocap_core PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
