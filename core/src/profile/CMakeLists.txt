# core/profile: the calibration profile's text format (profile.h); read on the device.
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/profile_parse.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/profile_format.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/profile_validate.cpp)
