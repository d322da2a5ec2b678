# tests/vm/e2e: the end-to-end VM test (issue 4). Simulated glove frames go into vivid's HDMI
# output, loop back to its capture, are tracked by chromocapd and come out as CAN (candump +
# the DBC), USB HID (hidraw, an evdev gamepad, the libusb host client) and JSON lines, which
# must all agree. The database, colour model and frames are made on the host first (fixture).
include(${PROJECT_SOURCE_DIR}/tests/vm/vm_test.cmake)

# The writer's device-free checks, on the host (the device path is the VM test below).
chromocap_add_test(NAME capture_v4l2_output_test SOURCES v4l2_output_test.cpp
  LIBS chromocap::platform LABELS platform)

add_executable(e2e_vm_tool e2e_vm_tool.cpp vivid_loop.cpp evdev_record.cpp output_checks.cpp)
target_link_libraries(e2e_vm_tool PRIVATE chromocap::platform chromocap::core
  nlohmann_json::nlohmann_json chromocap::warnings)

if(TARGET chromocapd AND TARGET chromocap AND TARGET chromocap-host AND CHROMOCAP_HAVE_LIBUSBGX)
  set(_assets ${CMAKE_CURRENT_BINARY_DIR}/assets)
  add_test(NAME vm_end_to_end_assets
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/prepare_assets.sh $<TARGET_FILE:chromocap> ${_assets})
  set_tests_properties(vm_end_to_end_assets PROPERTIES FIXTURES_SETUP vm_e2e_assets LABELS vm TIMEOUT 600)
  chromocap_add_vm_test(NAME vm_end_to_end SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end.sh
    ARGS $<TARGET_FILE:e2e_vm_tool> $<TARGET_FILE:chromocapd> $<TARGET_FILE:chromocap-host> ${_assets}
    TIMEOUT 240)
  set_tests_properties(vm_end_to_end PROPERTIES FIXTURES_REQUIRED vm_e2e_assets)
else()
  # A VM test that cannot run must fail loudly, not vanish.
  add_test(NAME vm_end_to_end COMMAND sh -c
    "echo 'vm_end_to_end: needs chromocapd, the chromocap CLI, chromocap-host (libusb-1.0-0-dev) and libusbgx-dev' >&2; exit 1")
  set_tests_properties(vm_end_to_end PROPERTIES LABELS vm)
endif()
