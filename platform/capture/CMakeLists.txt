# Capture backends: V4L2 (always, Linux), libcamera and MJPEG when their libraries are found
# (CHROMOCAP_HAVE_LIBCAMERA / _LIBJPEG in the config header), OpenCV files, recordings.
target_sources(chromocap_platform PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/pixel_convert.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mjpeg_decoder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/capture_settings.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/capture_uri.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/v4l2_util.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/v4l2_buffers.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/v4l2_enumerate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/v4l2_source.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/v4l2_output.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reconnecting_source.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording_writer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording_source.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording_recover.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/opencv_sources.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frame_pairing.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libcamera_source.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frame_source_factory.cpp)
target_link_libraries(chromocap_platform PRIVATE ZLIB::ZLIB Threads::Threads)
if(CHROMOCAP_HAVE_LIBJPEG)
  target_link_libraries(chromocap_platform PRIVATE PkgConfig::TURBOJPEG)
endif()
if(CHROMOCAP_HAVE_LIBCAMERA)
  target_link_libraries(chromocap_platform PRIVATE PkgConfig::LIBCAMERA)
endif()
if(CHROMOCAP_HAVE_OPENCV)
  target_link_libraries(chromocap_platform PRIVATE ${OpenCV_LIBS})
  target_include_directories(chromocap_platform SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
