#!/bin/bash
# run-vm-test.sh [--mem MB] [--timeout SECONDS] [--with-vimc] <guest-script> [args...]
#
# Boots the stock Debian 12 kernel under qemu-system-x86_64 (TCG, no KVM, -smp 1) from a
# busybox initramfs, shares this machine's root read-only over 9p and runs <guest-script>
# with /bin/sh inside a chroot of it, so dynamically linked test binaries from the build tree
# run unchanged against real kernel drivers (vivid, vcan, dummy_hcd, uinput, ...).
#
# Exit status: 0 only if the guest script exited 0 (the guest prints a marker line carrying a
# per-run token; anything else — timeout, panic, missing marker — is a failure). A test that
# cannot run (no qemu, no kernel package) fails loudly: it never skips.
#
# Inside the guest (see tests/vm/README.md): $CHROMOCAP_VM_OUT is a writable directory that is
# the same path on the host; `modprobe` loads the VM kernel's modules; every CHROMOCAP_*
# variable of the caller is passed through; /tmp, /run, /dev/shm are tmpfs.
set -euo pipefail

VM_LIB=$(cd "$(dirname "${BASH_SOURCE[0]}")/lib" && pwd)
REPO=$(cd "$VM_LIB/../../.." && pwd)
VM_CACHE=${CHROMOCAP_VM_CACHE:-$REPO/build/vm-cache}
MEM=${CHROMOCAP_VM_MEM:-1024}
TIMEOUT=${CHROMOCAP_VM_TIMEOUT:-300}
WITH_VIMC=0
while [ $# -gt 0 ]; do
  case $1 in
    --mem) MEM=$2; shift 2;;
    --timeout) TIMEOUT=$2; shift 2;;
    --with-vimc) WITH_VIMC=1; shift;;
    --) shift; break;;
    -*) echo "run-vm-test: unknown option $1" >&2; exit 2;;
    *) break;;
  esac
done
[ $# -ge 1 ] || { echo "usage: $0 [--mem MB] [--timeout S] [--with-vimc] <guest-script> [args...]" >&2; exit 2; }
SCRIPT=$(realpath "$1"); shift
[ -f "$SCRIPT" ] || { echo "run-vm-test: FAIL: no guest script $SCRIPT" >&2; exit 1; }

. "$VM_LIB/kernel.sh"
vm_prepare_kernel
if [ "$WITH_VIMC" = 1 ]; then
  . "$VM_LIB/vimc.sh"
  exec 9>"$VM_CACHE/.lock"; flock 9
  vm_build_vimc
  flock -u 9
fi

mkdir -p "$VM_CACHE/runs"
RUNDIR=$(mktemp -d "$VM_CACHE/runs/$(basename "$SCRIPT" .sh).XXXXXX")
TOKEN=$(basename "$RUNDIR" | tr -c 'A-Za-z0-9_\n-' _)-$$
mkdir -p "$RUNDIR/bin"
# A copy, because the guest's /tmp is its own tmpfs (a script in the host's /tmp is not visible).
cp "$SCRIPT" "$RUNDIR/guest.sh"
cat > "$RUNDIR/bin/modprobe" <<MOD
#!/bin/sh
exec /usr/sbin/modprobe -d "$VM_KROOT" "\$@"
MOD
chmod +x "$RUNDIR/bin/modprobe"
{
  echo "#!/bin/sh"
  echo "export PATH=$RUNDIR/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"
  echo "export HOME=/tmp LANG=C.UTF-8"
  echo "export CHROMOCAP_VM_OUT=$RUNDIR CHROMOCAP_VM_KVER=$VM_KVER CHROMOCAP_VM_KROOT=$VM_KROOT"
  echo "export CHROMOCAP_VM_LIB=$VM_LIB CHROMOCAP_SOURCE_DIR=${CHROMOCAP_SOURCE_DIR:-$REPO}"
  while IFS='=' read -r name _; do
    case $name in CHROMOCAP_VM_*|CHROMOCAP_SOURCE_DIR) ;; CHROMOCAP_*) echo "export $name=$(printf %q "${!name}")";; esac
  done < <(env)
  echo "cd $RUNDIR"
  echo "export CHROMOCAP_VM_SCRIPT_DIR=$(dirname "$SCRIPT")"
  printf 'exec /bin/bash %q' "$RUNDIR/guest.sh"; printf ' %q' "$@"; echo
} > "$RUNDIR/run.sh"

echo "run-vm-test: booting $VM_KVER for $SCRIPT (run dir $RUNDIR)"
set +e
timeout --foreground -k 5 "$TIMEOUT" qemu-system-x86_64 \
  -machine pc -cpu max -smp 1 -m "$MEM" -nodefaults -display none -no-reboot \
  -serial stdio -monitor none \
  -kernel "$VM_KERNEL" -initrd "$VM_INITRAMFS" \
  -append "console=ttyS0 panic=-1 loglevel=4 mitigations=off rdinit=/init chromocap.run=$RUNDIR/run.sh chromocap.out=$RUNDIR chromocap.token=$TOKEN" \
  -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap \
  -virtfs local,path="$RUNDIR",mount_tag=out,security_model=none,multidevs=remap \
  </dev/null 2>&1 | tee "$RUNDIR/console.log"
qemu_rc=${PIPESTATUS[0]}
set -e

if grep -q "CHROMOCAP-VM-RESULT $TOKEN PASS" <(tr -d '\r' < "$RUNDIR/console.log"); then
  echo "run-vm-test: PASS ($SCRIPT)"
  [ "${CHROMOCAP_VM_KEEP:-0}" = 1 ] || rm -rf "$RUNDIR"
  exit 0
fi
verdict=$(tr -d '\r' < "$RUNDIR/console.log" | grep -o "CHROMOCAP-VM-RESULT $TOKEN .*" || true)
[ $qemu_rc -eq 124 ] && verdict="timeout after ${TIMEOUT}s"
echo "run-vm-test: FAIL ($SCRIPT): ${verdict:-no result marker (qemu exit $qemu_rc)}; console and artifacts kept in $RUNDIR" >&2
exit 1
