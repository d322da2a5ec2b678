# tests/vm/arm64: the arm64 appliance booted under qemu-system-aarch64 (issue 10 point 3).
# run-arm64-test.sh installs the cross-built arm64 .debs on a Debian 12 arm64 image, boots it
# with systemd and checks, with tests/vm/e2e's tools and assets, that chromocapd came up by
# itself and tracks vivid's looped frames out through the HID gadget and vcan0.
add_executable(arm64_raw_frames raw_frames.cpp)
target_link_libraries(arm64_raw_frames PRIVATE chromocap::platform chromocap::warnings)

if(TARGET chromocapd AND TARGET chromocap AND TARGET chromocap-host AND CHROMOCAP_HAVE_LIBUSBGX)
  # build-debs.sh first (a no-op when ./test.sh has just built them), so the test never boots
  # packages older than the source; then the three boots (cached images: docs/VM_TESTS.md).
  add_test(NAME vm_arm64_appliance COMMAND sh -c
    "\"$1\" && exec \"$2\" \"$3\" \"$4\" \"$5\" \"$6\"" vm_arm64_appliance
    ${CMAKE_CURRENT_SOURCE_DIR}/build-debs.sh ${CMAKE_CURRENT_SOURCE_DIR}/run-arm64-test.sh
    ${PROJECT_SOURCE_DIR}/build/deb-arm64 $<TARGET_FILE:e2e_vm_tool> $<TARGET_FILE:arm64_raw_frames>
    ${CMAKE_BINARY_DIR}/tests/vm/e2e/assets)
  set_tests_properties(vm_arm64_appliance PROPERTIES FIXTURES_REQUIRED vm_e2e_assets LABELS vm
    TIMEOUT 3600 RUN_SERIAL TRUE)
else()
  add_test(NAME vm_arm64_appliance COMMAND sh -c
    "echo 'vm_arm64_appliance: needs chromocapd, the chromocap CLI, chromocap-host (libusb-1.0-0-dev) and libusbgx-dev' >&2; exit 1")
  set_tests_properties(vm_arm64_appliance PROPERTIES LABELS vm)
endif()
