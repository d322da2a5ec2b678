#!/bin/bash
# tests/vm/arm64/build-debs.sh: the arm64 packages the arm64 appliance VM test installs,
# cross-built with the deb-arm64 preset into build/deb-arm64/: chromocap (the appliance),
# chromocap-data and chromocap-host. Adds the foreign architecture arm64 and the arm64 -dev
# packages when missing (apt-get; as root or with sudo). Incremental: a no-op when nothing
# changed.
set -euo pipefail
cd "$(dirname "$0")/../../.."
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
dev="libpng-dev zlib1g-dev libturbojpeg0-dev libusbgx-dev libconfig-dev libusb-1.0-0-dev libstdc++6"
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
  echo "build-debs: dpkg --add-architecture arm64" >&2
  $sudo dpkg --add-architecture arm64
  $sudo apt-get update -qq
fi
missing=()
for p in $dev; do
  dpkg-query -W -f '${db:Status-Status}\n' "$p:arm64" 2> /dev/null | grep -qx installed || missing+=("$p:arm64")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "build-debs: apt-get install ${missing[*]}" >&2
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null ||
    { $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null; } ||
    { echo "build-debs: FAIL: apt-get install ${missing[*]}" >&2; exit 1; }
fi
cmake --preset deb-arm64 > /dev/null
cmake --build --preset deb-arm64 -j "$(nproc)"
out=build/deb-arm64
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
ls "$out"/chromocap_*_arm64.deb "$out"/chromocap-data_*_all.deb "$out"/chromocap-host_*_arm64.deb
