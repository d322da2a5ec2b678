# Host tests of the capture backends' pure parts (conversion, MJPEG errors, URIs, recordings,
# pairing, files). The V4L2/libcamera paths run on real drivers in the VM tests below.
chromocap_add_test(NAME capture_pixel_convert_test SOURCES pixel_convert_test.cpp
  LIBS chromocap::platform LABELS platform)
chromocap_add_test(NAME capture_uri_test SOURCES capture_uri_test.cpp
  LIBS chromocap::platform LABELS platform)
chromocap_add_test(NAME capture_recording_test SOURCES recording_test.cpp
  LIBS chromocap::platform ZLIB::ZLIB LABELS platform)
chromocap_add_test(NAME capture_recording_fault_test SOURCES recording_fault_test.cpp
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

# VM tests (label vm): real drivers under qemu through tests/vm/run-vm-test.sh.
include(${PROJECT_SOURCE_DIR}/tests/vm/vm_test.cmake)
chromocap_add_vm_test(NAME vm_harness_selftest
  SCRIPT ${PROJECT_SOURCE_DIR}/tests/vm/selftest/harness_pass.sh ARGS one "two words" TIMEOUT 240)
chromocap_add_vm_test(NAME vm_harness_failure_is_reported
  SCRIPT ${PROJECT_SOURCE_DIR}/tests/vm/selftest/harness_fail.sh TIMEOUT 240)
set_tests_properties(vm_harness_failure_is_reported PROPERTIES WILL_FAIL TRUE)

add_executable(capture_vivid_vm_test vivid_vm_test.cpp)
target_link_libraries(capture_vivid_vm_test PRIVATE chromocap::platform GTest::gtest GTest::gtest_main chromocap::warnings)
chromocap_add_vm_test(NAME vm_capture_vivid
  SCRIPT ${PROJECT_SOURCE_DIR}/tests/vm/capture/vivid.sh ARGS $<TARGET_FILE:capture_vivid_vm_test> TIMEOUT 240)

if(CHROMOCAP_HAVE_LIBCAMERA)
  add_executable(capture_libcamera_vm_test libcamera_vm_test.cpp)
  target_link_libraries(capture_libcamera_vm_test PRIVATE chromocap::platform GTest::gtest GTest::gtest_main chromocap::warnings)
  chromocap_add_vm_test(NAME vm_capture_libcamera_vimc
    SCRIPT ${PROJECT_SOURCE_DIR}/tests/vm/capture/libcamera_vimc.sh ARGS $<TARGET_FILE:capture_libcamera_vm_test>
    TIMEOUT 240 VM_ARGS --with-vimc)
endif()
