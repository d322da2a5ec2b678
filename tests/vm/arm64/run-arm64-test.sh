#!/bin/bash
# run-arm64-test.sh <deb dir> <e2e_vm_tool> <arm64_raw_frames> <assets dir>
#
# The arm64 appliance booted end to end (issue 10 point 3): the packaged chromocap for arm64,
# installed on a minimal Debian 12 arm64 root filesystem and booted with Debian's arm64 kernel
# under qemu-system-aarch64 -M virt -cpu cortex-a72 with systemd as init. The service must come
# up by itself and track vivid's looped glove frames; its poses are read back from the HID
# gadget (dummy_hcd's host side: hidraw and chromocap-host over libusb) and from vcan0
# (candump), and checked here with the end-to-end test's own tools (tests/vm/e2e).
#
#   <deb dir>       holds chromocap_*_arm64.deb, chromocap-data_*_all.deb, chromocap-host_*_arm64.deb
#                   (tests/vm/arm64/build-debs.sh)
#   <assets dir>    tests/vm/e2e/prepare_assets.sh's database, colour model and frames
# --base-only <deb dir>: only prepare (or check) the cached base image, e.g. to warm a cache.
#
# Three images; the first two are cached in $CHROMOCAP_ARM64_CACHE (default
# ~/.cache/chromocap/arm64, shared by every clone; the two most recent bases and three
# appliance images are kept), run directories go to build/vm-cache/arm64/runs:
#   base-<key>.img    mmdebstrap --variant=extract, then a first boot that runs Debian's
#                     maintainer scripts natively (lib/stage-base.sh); key: packages.txt
#                     (which must list every Depends of the .debs), the kernel, these scripts
#   app-<key>.qcow2   a copy-on-write layer over it with the .debs and the test's set-up
#                     installed by a second boot (lib/stage-app.sh); key: base + the .debs,
#                     guest/ and the assets
#   run.qcow2         a throw-away layer per test run: systemd boots, the test units check
# Exit 0 only on a pass; a missing tool, package, marker, a timeout or any check failing is a
# failure, never a skip.
set -euo pipefail
A64_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
A64_LIB=$A64_DIR/lib
REPO=$(cd "$A64_DIR/../../.." && pwd -P)
VM_CACHE=${CHROMOCAP_VM_CACHE:-$REPO/build/vm-cache}
# The kernel and the images are content-addressed (their names carry the key), so clones and
# CI runs share them, as they share ccache: a fresh clone boots the cached image at once.
A64_CACHE=${CHROMOCAP_ARM64_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/chromocap/arm64}
A64_RUNS=$VM_CACHE/arm64/runs            # per clone: console logs and artifacts of failed runs
A64_DISK_MB=${CHROMOCAP_ARM64_DISK_MB:-2048}
# Seconds per boot: the image builds (first and second boot, cached) and the test boot.
IMAGE_TIMEOUT=${CHROMOCAP_ARM64_IMAGE_TIMEOUT:-3000}
BOOT_TIMEOUT=${CHROMOCAP_ARM64_TIMEOUT:-900}
BASE_ONLY=0
if [ "${1:-}" = --base-only ]; then BASE_ONLY=1; shift; set -- "$1" - - -; fi
[ $# -eq 4 ] || { echo "usage: $0 [--base-only] <deb dir> <e2e_vm_tool> <arm64_raw_frames> <assets dir>" >&2; exit 2; }
DEBS=$(realpath "$1") TOOL=$(realpath "$2") RAW=$(realpath "$3") ASSETS=$4

. "$A64_LIB/kernel.sh"
. "$A64_LIB/rootfs.sh"
for t in qemu-system-aarch64:qemu-system-arm qemu-img:qemu-utils mmdebstrap:mmdebstrap mke2fs:e2fsprogs python3:python3; do
  command -v "${t%%:*}" > /dev/null || a64_die "${t%%:*} missing: apt-get install ${t#*:}"
done
/usr/bin/python3 -c "import canmatrix" 2> /dev/null || a64_die "python3-canmatrix missing: apt-get install python3-canmatrix"
debs=()
[ $BASE_ONLY = 1 ] || {
for f in "$TOOL" "$RAW"; do [ -x "$f" ] || a64_die "missing program $f"; done
ASSETS=$(realpath "$ASSETS")
for f in e2e.chromodb colours.txt frames/truth.jsonl; do
  [ -f "$ASSETS/$f" ] || a64_die "missing $ASSETS/$f (the vm_end_to_end_assets fixture makes it)"
done
for p in chromocap_ chromocap-data_ chromocap-host_; do
  d=$(ls -t "$DEBS/$p"*_{arm64,all}.deb 2> /dev/null | head -n 1 || true)
  [ -n "$d" ] || a64_die "no $p*.deb for arm64 in $DEBS (tests/vm/arm64/build-debs.sh builds them)"
  debs+=("$d")
done
}

mkdir -p "$A64_CACHE"
exec 8> "$A64_CACHE/.lock"
flock 8                                   # one arm64 run at a time per cache
A64_TMP=$(mktemp -d "$A64_CACHE/tmp.XXXXXX")
trap 'rm -rf "$A64_TMP"' EXIT
t0=$(date +%s)
a64_prepare_kernel

# a64_boot <disk> <format> <stage: run|boot> <run dir> <label>: boots the VM, console to
# <run dir>/console.log; returns 0 when the console carries the marker with the run's token
# and the word the stage must end with (PASS for run, GUEST-DONE for boot).
a64_boot() {
  local disk=$1 fmt=$2 stage=$3 rundir=$4 label=$5 token want rc limit
  token=$(basename "$rundir" | tr -c 'A-Za-z0-9_\n-' _)-$$
  if [ "$stage" = run ]; then want=PASS limit=$IMAGE_TIMEOUT; else want=GUEST-DONE limit=$BOOT_TIMEOUT; fi
  echo "arm64-test: $label: booting $A64_KVER (qemu-system-aarch64 -M virt -cpu cortex-a72 -smp 2, TCG)" >&2
  local s; s=$(date +%s)
  set +e
  timeout --foreground -k 5 "$limit" qemu-system-aarch64 \
    -M virt -cpu cortex-a72 -smp 2 -m 1024 -nodefaults -display none -no-reboot \
    -serial stdio -monitor none \
    -kernel "$A64_VMLINUZ" -initrd "$A64_INITRAMFS" \
    -append "console=ttyAMA0 panic=-1 loglevel=4 mitigations=off systemd.show_status=error chromocap.stage=$stage chromocap.token=$token" \
    -drive "file=${disk//,/,,},if=virtio,format=$fmt,cache=unsafe,discard=unmap" \
    -virtfs "local,path=${rundir//,/,,},mount_tag=out,security_model=none,multidevs=remap" \
    < /dev/null > "$rundir/console.log" 2>&1
  rc=$?
  set -e
  echo "arm64-test: $label: qemu exited $rc after $(($(date +%s) - s)) s" >&2
  if grep -q "CHROMOCAP-ARM64-RESULT $token $want" <(tr -d '\r' < "$rundir/console.log"); then return 0; fi
  local verdict; verdict=$(tr -d '\r' < "$rundir/console.log" | grep -o "CHROMOCAP-ARM64-RESULT $token .*" | head -n 1 || true)
  [ $rc -eq 124 ] && verdict="timeout after ${limit}s"
  tail -n 40 "$rundir/console.log" >&2
  a64_die "$label: ${verdict:-no result marker (qemu exit $rc)}; console and artifacts in $rundir"
}

new_rundir() { mkdir -p "$A64_RUNS"; realpath "$(mktemp -d "$A64_RUNS/$1.XXXXXX")"; }
# Keeps the $2 most recently used images matching $1 (the one in use was touched last).
evict() { ls -t "$A64_CACHE"/$1 2> /dev/null | tail -n +$(($2 + 1)) | while IFS= read -r f; do rm -f "$f"; done; }

# 1. The base image: Debian packages only.
pkgs=$(a64_package_list "${debs[@]}")
base_key=$( { echo "$pkgs"; echo "$A64_KVER $A64_DISK_MB"; cat "$A64_LIB/rootfs.sh" "$A64_LIB/stage-base.sh" "$A64_KDIR/.complete"; } |
  sha256sum | cut -c1-16)
base=$A64_CACHE/base-$base_key.img
if [ ! -f "$base" ]; then
  s=$(date +%s)
  a64_make_rootfs "$A64_TMP/base.img" "$pkgs"
  rd=$(new_rundir base)
  cp "$A64_LIB/stage-base.sh" "$rd/stage.sh"
  a64_boot "$A64_TMP/base.img" raw run "$rd" "first boot (dpkg --install of the base packages)"
  mv "$A64_TMP/base.img" "$base"
  rm -rf "$rd"
  echo "arm64-test: base image $base built in $(($(date +%s) - s)) s" >&2
else
  echo "arm64-test: base image $base (cached)" >&2
fi
touch "$base"; evict 'base-*.img' 2

[ $BASE_ONLY = 0 ] || exit 0

# 2. The appliance image: the .debs and the test's set-up on a layer over the base.
rd=$(new_rundir app)
mkdir -p "$rd/debs" "$rd/assets"
cp "${debs[@]}" "$rd/debs/"
cp -r "$A64_DIR/guest" "$rd/guest"
cp "$ASSETS/e2e.chromodb" "$ASSETS/colours.txt" "$rd/assets/"
"$RAW" "$ASSETS/frames" "$A64_TMP/frames" > "$rd/frames.txt" || a64_die "arm64_raw_frames failed"
[ "$(cut -d' ' -f1 "$rd/frames.txt")" = 640x480 ] || a64_die "the frames are $(cat "$rd/frames.txt"), vivid's loop runs at 640x480"
cat "$A64_TMP"/frames/frame_*.rgb > "$rd/assets/frames.rgb"
app_key=$( { echo "$base_key"; cd "$rd" && find debs guest assets -type f | LC_ALL=C sort | xargs -d '\n' sha256sum; cat "$A64_LIB/stage-app.sh"; } |
  sha256sum | cut -c1-16)
app=$A64_CACHE/app-$app_key.qcow2
if [ ! -f "$app" ]; then
  s=$(date +%s)
  qemu-img create -q -f qcow2 -b "$base" -F raw "$A64_TMP/app.qcow2"
  cp "$A64_LIB/stage-app.sh" "$rd/stage.sh"
  a64_boot "$A64_TMP/app.qcow2" qcow2 run "$rd" "second boot (dpkg --install of the chromocap .debs)"
  mv "$A64_TMP/app.qcow2" "$app"
  echo "arm64-test: appliance image $app built in $(($(date +%s) - s)) s" >&2
else
  echo "arm64-test: appliance image $app (cached)" >&2
fi
touch "$app"; evict 'app-*.qcow2' 3
rm -rf "$rd"

# 3. The test boot, on a throw-away layer: systemd brings the appliance up, the test units
# read back, the host checks.
rd=$(new_rundir test)
qemu-img create -q -f qcow2 -b "$app" -F qcow2 "$A64_TMP/run.qcow2"
s=$(date +%s)
a64_boot "$A64_TMP/run.qcow2" qcow2 boot "$rd" "test boot (systemd, chromocapd.service)"
boot_s=$(($(date +%s) - s))
grep 'chromocap-arm64-\(feed\|check\)' "$rd/console.log" | tr -d '\r' >&2 || true
cd "$rd"
for f in tracker.jsonl can.log host.jsonl host.err gamepad.raw; do [ -s "$f" ] || a64_die "the guest left no $f (in $rd)"; done
lines=$(wc -l < tracker.jsonl)
tail -n 1 tracker.jsonl | grep -q '"found":false' || a64_die "the last pose on stop is not neutral ($rd)"
head -n $((lines - 1)) tracker.jsonl > tracked.jsonl
fail_checks() { a64_die "$1 (artifacts in $rd)"; }
"$TOOL" check-track tracked.jsonl "$ASSETS/frames/truth.jsonl" 0.8 20 || fail_checks "not a real tracking result"
dbc=$REPO/firmware/chromocap.dbc decode=$REPO/tests/vm/output/decode_can.py
/usr/bin/python3 "$decode" "$dbc" can.log tracker.jsonl 0 ||
  /usr/bin/python3 "$decode" "$dbc" can.log tracked.jsonl 0 || fail_checks "CAN frames do not decode to the tracked poses"
"$TOOL" check-hidraw tracked.jsonl gamepad.raw 10 || fail_checks "hidraw gamepad reports differ from the tracker"
"$TOOL" check-host tracked.jsonl host.jsonl host.err "$(wc -l < host.jsonl)" || fail_checks "host-read vendor reports differ from the tracker"
[ "$(wc -l < host.jsonl)" -ge 15 ] || fail_checks "chromocap-host read only $(wc -l < host.jsonl) reports"
echo "arm64-test: PASS: $((lines - 1)) poses tracked on arm64, read back over CAN and USB HID; test boot ${boot_s} s, total $(($(date +%s) - t0)) s" >&2
[ "${CHROMOCAP_VM_KEEP:-0}" = 1 ] || rm -rf "$rd"
