# core/tracker: Tracker::track() (tracker.cpp) and one file per stage (pipeline.h lists them).
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/tracker.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tracker_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/search_region.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/locate_stage.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/classify_stage.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/background_stage.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/silhouette_gate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/detached_cut.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/touch_cut.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tracker_recovery.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/place_in_camera.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/blend_stage.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose_render.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/refine_stage.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rotation_search.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hypothesis_stage.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tracker_hypotheses.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ik_stage.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/multi_hand_tracker.cpp)
