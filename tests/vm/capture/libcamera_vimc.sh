# The libcamera backend against vimc (built out of tree into the VM kernel by
# run-vm-test.sh --with-vimc). $1 is the capture_libcamera_vm_test binary.
. "$CHROMOCAP_VM_LIB/guest.sh"
test_binary=$1
[ -x "$test_binary" ] || vm_fail "no test binary $test_binary (build the capture_libcamera_vm_test target)"
vm_modprobe vimc
vm_wait_for /dev/media0
vm_wait_for /dev/video2
# No udevd in the guest: libcamera's enumerator only takes devices udev has initialised.
for node in /dev/media* /dev/video* /dev/v4l-subdev*; do vm_fake_udev "$node"; done
export LIBCAMERA_LOG_LEVELS=${LIBCAMERA_LOG_LEVELS:-*:WARN}
"$test_binary" --gtest_color=no
