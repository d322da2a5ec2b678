#!/usr/bin/env bash
# Installs the Debian packages listed in tools/debian-packages.txt that are not installed yet.
# With --arch ARCH (arm64, armhf): instead the target libraries of the cross-built packages,
# tools/debian-packages-cross.txt as PACKAGE:ARCH, after `dpkg --add-architecture ARCH`.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
arch=""
if [ "${1:-}" = "--arch" ]; then
  arch=${2:?"install-deps: --arch needs arm64 or armhf"}
  case $arch in arm64|armhf) ;; *) echo "install-deps: --arch $arch: arm64 or armhf" >&2; exit 2 ;; esac
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
list=$here/debian-packages.txt suffix=""
if [ -n "$arch" ]; then
  list=$here/debian-packages-cross.txt suffix=":$arch"
  if ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
    echo "chromocap: dpkg --add-architecture $arch"
    $sudo dpkg --add-architecture "$arch"
    $sudo apt-get update -qq
  fi
fi
mapfile -t wanted < <(sed -e 's/#.*//' -e '/^\s*$/d' "$list")
missing=()
for entry in "${wanted[@]}"; do
  p=${entry%%|*}
  if [ "$p" != "$entry" ] && command -v "${entry#*|}" >/dev/null 2>&1; then continue; fi
  dpkg-query -W -f='${Status}' "$p$suffix" 2>/dev/null | grep -q "install ok installed" || missing+=("$p$suffix")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "chromocap: installing ${#missing[@]} Debian packages: ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
