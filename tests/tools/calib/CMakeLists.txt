# tests/tools/calib: camera, stereo and desk calibration on rendered targets with known truth.
foreach(name camera_calibration stereo_calibration desk_plane)
  chromocap_add_test(NAME ${name}_test SOURCES ${name}_test.cpp LIBS chromocap::calib LABELS tools)
endforeach()
chromocap_add_test(NAME colour_fit_test SOURCES colour_fit_test.cpp peak_alignment_test.cpp
  LIBS chromocap::calib chromocap::sim chromocap::poses LABELS tools)
# The whole path through the command line: simulate, calibrate camera/desk/hand (--length and
# --auto against the end-to-end test database), colours fit.
chromocap_add_test(NAME calibration_cli_test SOURCES calibration_cli_test.cpp
  LIBS chromocap::session chromocap::calib LABELS tools)
target_compile_definitions(calibration_cli_test PRIVATE CHROMOCAP_CLI="$<TARGET_FILE:chromocap>")
add_dependencies(calibration_cli_test chromocap)
# openSession --profile against the end-to-end test database (tests/tools/tracking's fixture).
chromocap_add_test(NAME session_profile_test SOURCES session_profile_test.cpp LIBS chromocap::session LABELS tools)
# §6.1.1 automatic hand size on simulated flat-hand frames against the end-to-end test database,
# through the library and through the command line.
chromocap_add_test(NAME hand_size_test SOURCES hand_size_test.cpp
  LIBS chromocap::session chromocap::calib LABELS tools)
chromocap_add_test(NAME calibrate_hand_cli_test SOURCES calibrate_hand_cli_test.cpp
  LIBS chromocap::session chromocap::calib LABELS tools)
target_compile_definitions(calibrate_hand_cli_test PRIVATE CHROMOCAP_CLI="$<TARGET_FILE:chromocap>")
add_dependencies(calibrate_hand_cli_test chromocap)
if(TARGET chromocapd)  # and the appliance's --scale-hand
  target_compile_definitions(calibrate_hand_cli_test PRIVATE CHROMOCAPD_PATH="$<TARGET_FILE:chromocapd>")
  add_dependencies(calibrate_hand_cli_test chromocapd)
endif()
# Every test above that tracks needs tests/tools/tracking's database fixture.
set_tests_properties(calibration_cli_test session_profile_test hand_size_test calibrate_hand_cli_test PROPERTIES FIXTURES_REQUIRED test_database
  ENVIRONMENT "CHROMOCAP_TEST_DB=${CMAKE_BINARY_DIR}/tests/tools/tracking/e2e-test.chromodb;CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
