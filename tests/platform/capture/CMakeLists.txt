# Host tests of the capture backends' pure parts (conversion, MJPEG errors, URIs, recordings,
# pairing, files). The V4L2/libcamera paths run on real drivers in the VM tests below.
chromocap_add_test(NAME capture_pixel_convert_test SOURCES pixel_convert_test.cpp
  LIBS chromocap::platform LABELS platform)
chromocap_add_test(NAME capture_uri_test SOURCES capture_uri_test.cpp
  LIBS chromocap::platform LABELS platform)
chromocap_add_test(NAME capture_recording_test SOURCES recording_test.cpp
  LIBS chromocap::platform LABELS platform)
chromocap_add_test(NAME capture_pairing_test SOURCES frame_pairing_test.cpp
  LIBS chromocap::platform LABELS platform)
if(CHROMOCAP_HAVE_LIBJPEG)
  chromocap_add_test(NAME capture_mjpeg_test SOURCES mjpeg_decoder_test.cpp
    LIBS chromocap::platform PkgConfig::TURBOJPEG LABELS platform)
endif()
if(CHROMOCAP_HAVE_OPENCV)
  chromocap_add_test(NAME capture_file_sources_test SOURCES file_sources_test.cpp
    LIBS chromocap::platform ${OpenCV_LIBS} LABELS platform)
  target_include_directories(capture_file_sources_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
