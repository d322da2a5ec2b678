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
