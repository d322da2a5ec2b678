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
# variable of the caller is passed through; /tmp, /run, /dev/shm are tmpfs, but the checkout,
# build tree and VM cache stay visible at their own paths even when they live there.
set -euo pipefail

VM_LIB=$(cd "$(dirname "${BASH_SOURCE[0]}")/lib" && pwd -P)
REPO=$(cd "$VM_LIB/../../.." && pwd -P)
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
RUNDIR=$(realpath "$(mktemp -d "$VM_CACHE/runs/$(basename "$SCRIPT" .sh).XXXXXX")")
TOKEN=$(basename "$RUNDIR" | tr -c 'A-Za-z0-9_\n-' _)-$$
mkdir -p "$RUNDIR/bin"
# A copy, because the guest's /tmp is its own tmpfs (a script in the host's /tmp is not visible).
cp "$SCRIPT" "$RUNDIR/guest.sh"
# Every path below is written with printf %q (or one per line), so a checkout in a path with
# spaces or shell characters works; nothing path-like goes on the kernel command line.
{ echo '#!/bin/sh'; printf 'exec /usr/sbin/modprobe -d %q "$@"\n' "$VM_KROOT"; } > "$RUNDIR/bin/modprobe"
chmod +x "$RUNDIR/bin/modprobe"
SOURCE_DIR=${CHROMOCAP_SOURCE_DIR:-$REPO}
{
  echo "#!/bin/sh"
  printf 'export PATH=%q\n' "$RUNDIR/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"
  echo "export HOME=/tmp LANG=C.UTF-8"
  printf 'export CHROMOCAP_VM_OUT=%q CHROMOCAP_VM_KVER=%q CHROMOCAP_VM_KROOT=%q\n' "$RUNDIR" "$VM_KVER" "$VM_KROOT"
  printf 'export CHROMOCAP_VM_LIB=%q CHROMOCAP_SOURCE_DIR=%q\n' "$VM_LIB" "$SOURCE_DIR"
  while IFS='=' read -r name _; do
    case $name in CHROMOCAP_VM_*|CHROMOCAP_SOURCE_DIR) ;; CHROMOCAP_*) echo "export $name=$(printf %q "${!name}")";; esac
  done < <(env)
  printf 'cd %q\n' "$RUNDIR"
  printf 'export CHROMOCAP_VM_SCRIPT_DIR=%q\n' "$(dirname "$SCRIPT")"
  printf 'exec /bin/bash %q' "$RUNDIR/guest.sh"; printf ' %q' "$@"; echo
} > "$RUNDIR/run.sh"
# vm.paths (read by lib/init.sh): the run directory, then the host paths the guest must see
# although the guest's tmpfs /tmp, /root, ... cover them: the checkout, the VM cache, the
# source and build trees, the script's folder and the folder of every absolute argument.
{
  echo "$RUNDIR"
  {
    for p in "$REPO" "$VM_CACHE" "$SOURCE_DIR" "${CHROMOCAP_BUILD_DIR:-}" "$(dirname "$SCRIPT")"; do
      if [ -n "$p" ] && [ -d "$p" ]; then realpath "$p"; fi
    done
    for a in "$@"; do
      case $a in /*) if [ -d "$a" ]; then realpath "$a"; elif [ -e "$a" ]; then realpath "$(dirname "$a")"; fi;; esac
    done
  } | grep -v '^/$' | sort -u | awk '{ print length($0) "\t" $0 }' | sort -s -n -k1,1 | cut -f2-
} > "$RUNDIR/vm.paths"

echo "run-vm-test: booting $VM_KVER for $SCRIPT (run dir $RUNDIR)"
set +e
timeout --foreground -k 5 "$TIMEOUT" qemu-system-x86_64 \
  -machine pc -cpu max -smp 1 -m "$MEM" -nodefaults -display none -no-reboot \
  -serial stdio -monitor none \
  -kernel "$VM_KERNEL" -initrd "$VM_INITRAMFS" \
  -append "console=ttyS0 panic=-1 loglevel=4 mitigations=off rdinit=/init chromocap.token=$TOKEN" \
  -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap \
  -virtfs "local,path=${RUNDIR//,/,,},mount_tag=out,security_model=none,multidevs=remap" \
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
