# Harness self-test: the guest sees the host's tools, a writable $CHROMOCAP_VM_OUT, the VM
# kernel's modules and the caller's CHROMOCAP_* variables.
. "$CHROMOCAP_VM_LIB/guest.sh"
[ "$(uname -r)" = "$CHROMOCAP_VM_KVER" ] || vm_fail "kernel $(uname -r) is not $CHROMOCAP_VM_KVER"
[ -n "${CHROMOCAP_BUILD_DIR:-}" ] || vm_fail "CHROMOCAP_BUILD_DIR not passed through"
echo ok > "$CHROMOCAP_VM_OUT/written" && [ "$(cat "$CHROMOCAP_VM_OUT/written")" = ok ] || vm_fail "out dir"
vm_modprobe vivid n_devs=1
vm_wait_for /dev/video0
[ "$#" = 2 ] && [ "$2" = "two words" ] || vm_fail "arguments not passed verbatim: $*"
vm_log "harness ok"
# The checkout and the build tree are the host's, at their own paths, wherever the clone lives
# (under /tmp or /root, or in a path with a space), though /tmp and /root are the guest's tmpfs.
[ -f "$CHROMOCAP_SOURCE_DIR/tests/vm/run-vm-test.sh" ] || vm_fail "checkout not visible at $CHROMOCAP_SOURCE_DIR"
[ -f "$CHROMOCAP_BUILD_DIR/CMakeCache.txt" ] || vm_fail "build tree not visible at $CHROMOCAP_BUILD_DIR"
[ "$(stat -f -c %T /tmp)" = tmpfs ] || vm_fail "the guest's /tmp is not its own tmpfs"
echo scratch > /tmp/scratch && [ "$(cat /tmp/scratch)" = scratch ] || vm_fail "/tmp not writable"
vm_log "checkout $CHROMOCAP_SOURCE_DIR and build $CHROMOCAP_BUILD_DIR visible"
