# tests/platform/output: the pure wire formats and the sinks that run without kernel devices.
# The kernel-driver tests (vcan, dummy_hcd gadget, uinput) are in tests/vm/output.
set(_out_libs chromocap::platform chromocap::core nlohmann_json::nlohmann_json)
foreach(t hid_descriptor pose_report input_mapping can_dbc pose_json pose_sink)
  chromocap_add_test(NAME output_${t}_test SOURCES ${t}_test.cpp LIBS ${_out_libs}
                     LABELS platform output)
  target_include_directories(output_${t}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
