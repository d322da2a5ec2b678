# Capture on a real V4L2 driver: vivid with one webcam-style capture node. $1 is the
# capture_vivid_vm_test binary (GoogleTest); it unbinds/rebinds vivid itself for the unplug.
. "$CHROMOCAP_VM_LIB/guest.sh"
test_binary=$1
[ -x "$test_binary" ] || vm_fail "no test binary $test_binary (build the capture_vivid_vm_test target)"
vm_modprobe vivid n_devs=1 node_types=0x1 input_types=0x0
vm_wait_for /dev/video0
vm_log "vivid: $(cat /sys/class/video4linux/video0/name)"
CHROMOCAP_VIVID_DEVICE=/dev/video0 "$test_binary" --gtest_color=no
