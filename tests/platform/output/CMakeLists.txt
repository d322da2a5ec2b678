# tests/platform/output: the pure wire formats and the sinks that run without kernel devices.
# The kernel-driver tests (vcan, dummy_hcd gadget, uinput) are in tests/vm/output.
set(_out_libs chromocap::platform chromocap::core nlohmann_json::nlohmann_json)
foreach(t hid_descriptor pose_report input_mapping can_dbc pose_json body_json pose_sink)
  chromocap_add_test(NAME output_${t}_test SOURCES ${t}_test.cpp LIBS ${_out_libs}
                     LABELS platform output)
  target_include_directories(output_${t}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# The VM probe and the real-kernel-driver tests (guest scripts in tests/vm/output).
add_executable(output_vm_probe output_vm_probe.cpp)
target_include_directories(output_vm_probe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(output_vm_probe PRIVATE chromocap::platform chromocap::warnings)
include(${PROJECT_SOURCE_DIR}/tests/vm/vm_test.cmake)
set(_vm ${PROJECT_SOURCE_DIR}/tests/vm/output)
chromocap_add_vm_test(NAME vm_output_can SCRIPT ${_vm}/can.sh
  ARGS $<TARGET_FILE:output_vm_probe> TIMEOUT 240)
chromocap_add_vm_test(NAME vm_output_uinput SCRIPT ${_vm}/uinput.sh
  ARGS $<TARGET_FILE:output_vm_probe> TIMEOUT 120)
if(CHROMOCAP_HAVE_LIBUSBGX AND CHROMOCAP_HAVE_LIBUSB)
  chromocap_add_vm_test(NAME vm_output_hid SCRIPT ${_vm}/hid.sh
    ARGS $<TARGET_FILE:output_vm_probe> $<TARGET_FILE:chromocap-host> TIMEOUT 200)
else()
  # A VM test that cannot run must fail loudly, not vanish.
  add_test(NAME vm_output_hid COMMAND sh -c "echo 'vm_output_hid: needs libusbgx-dev and libusb-1.0-0-dev' >&2; exit 1")
  set_tests_properties(vm_output_hid PROPERTIES LABELS vm)
endif()
