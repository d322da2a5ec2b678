# tests/tools/calib: camera, stereo and desk calibration on rendered targets with known truth.
foreach(name camera_calibration stereo_calibration desk_plane)
  chromocap_add_test(NAME ${name}_test SOURCES ${name}_test.cpp LIBS chromocap::calib LABELS tools)
endforeach()
chromocap_add_test(NAME colour_fit_test SOURCES colour_fit_test.cpp peak_alignment_test.cpp
  LIBS chromocap::calib chromocap::sim chromocap::poses LABELS tools)
