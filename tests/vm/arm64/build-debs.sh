#!/bin/bash
# tests/vm/arm64/build-debs.sh [arm64|armhf]: the packages of the appliance cross-built for
# ARCH (default arm64, the packages the arm64 appliance VM test installs) with the deb-ARCH
# preset into build/deb-ARCH/: chromocap (the appliance), chromocap-data and chromocap-host.
# Adds the foreign architecture and its -dev packages when missing (tools/install-deps.sh
# --arch ARCH; as root or with sudo). Incremental: a no-op when nothing changed.
set -euo pipefail
cd "$(dirname "$0")/../../.."
arch=${1:-arm64}
case $arch in arm64|armhf) ;; *) echo "build-debs: architecture '$arch': arm64 or armhf" >&2; exit 2 ;; esac
tools/install-deps.sh --arch "$arch" ||
  { echo "build-debs: FAIL: tools/install-deps.sh --arch $arch" >&2; exit 1; }
cmake --preset "deb-$arch" > /dev/null
cmake --build --preset "deb-$arch" -j "$(nproc)"
out=build/deb-$arch
newest=$(ls -t "$out"/firmware/chromocapd "$out"/firmware/chromocap-gadget "$out"/tools/hostclient/chromocap-host \
  deploy/*/* deploy/*.conf docs/DEPLOY.md cmake/ChromocapPackaging.cmake | head -n 1)
for p in chromocap_ chromocap-data_ chromocap-host_; do
  d=$(ls "$out/$p"*.deb 2> /dev/null | head -n 1 || true)
  if [ -z "$d" ] || [ "$newest" -nt "$d" ]; then stale=1; fi
done
if [ "${stale:-0}" = 1 ]; then
  (cd "$out" && cpack -G DEB -D "CPACK_COMPONENTS_ALL=appliance;data;host" > cpack.log 2>&1) ||
    { tail -n 20 "$out/cpack.log" >&2; echo "build-debs: FAIL: cpack" >&2; exit 1; }
fi
ls "$out"/chromocap_*_"$arch".deb "$out"/chromocap-data_*_all.deb "$out"/chromocap-host_*_"$arch".deb
