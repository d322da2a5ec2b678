# core/tracker: Tracker::track() (tracker.cpp) and one file per stage (pipeline.h lists them).
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/tracker.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tracker_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/search_region.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/region_classifier.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/place_in_camera.cpp)
