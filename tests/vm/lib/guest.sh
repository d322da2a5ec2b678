# Helpers for guest scripts (source "$CHROMOCAP_VM_LIB/guest.sh"). The guest runs as root in a
# chroot of the host's root filesystem, read-only except tmpfs /tmp /run /dev/shm /root and
# $CHROMOCAP_VM_OUT (writable, the same path on the host, kept on failure).
set -euo pipefail

vm_log() { echo "[guest] $*"; }
vm_fail() { echo "[guest] FAIL: $*"; exit 1; }

# vm_modprobe module [params...]: loads a module of the VM's kernel, failing loudly.
vm_modprobe() { modprobe "$@" || vm_fail "modprobe $*"; }

# vm_fake_udev /dev/node: libcamera's device enumerator asks udev whether a device is
# initialised; there is no udevd in the guest, so write the database entry it reads.
vm_fake_udev() {
  local node=$1 mm
  mm=$(stat -c '%t %T' "$node") || vm_fail "no device $node"
  set -- $mm
  mkdir -p /run/udev/data
  echo "I:1" > "/run/udev/data/c$((16#$1)):$((16#$2))"
}

# vm_wait_for path [tenths-of-seconds]: waits (bounded) for a path to appear.
vm_wait_for() {
  local path=$1 n=${2:-50} i=0
  until [ -e "$path" ]; do
    i=$((i + 1)); [ $i -gt "$n" ] && vm_fail "timed out waiting for $path"; sleep 0.1
  done
}
