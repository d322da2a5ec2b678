# Sourced by run-arm64-test.sh. Makes the arm64 Debian 12 root filesystem without running any
# arm64 code on the host (there is no binfmt_misc here): mmdebstrap --variant=extract only
# downloads the packages (apt resolves their dependencies) and unpacks them with dpkg-deb, and
# keeps the .debs in /var/cache/apt/archives; the merged-/usr symlinks come from mmdebstrap's
# own setup hook (shell and dpkg --root on the host). What Debian's maintainer scripts do
# (users, alternatives, systemd's set-up, ...) happens in the VM: lib/stage-base.sh runs
# `dpkg --install` of those .debs natively on the emulated cortex-a72 at the first boot.

# The package list (packages.txt), comma-separated. Every Depends: of the .debs under test
# must be in it: the base image is built from this list alone (its cache key), so a missing
# one is an error now, not a dpkg failure after the base image was built.
a64_package_list() {  # $@ = .debs
  local list deb dep
  list=$(grep -v '^[[:space:]]*\(#\|$\)' "$A64_DIR/packages.txt" | sort -u)
  for deb in "$@"; do
    for dep in $(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed 's/(.*)//; s/|.*//; s/:any//; s/[[:space:]]//g'); do
      case $dep in chromocap*) continue;; esac
      printf '%s\n' "$list" | grep -qx "$dep" ||
        a64_die "$(basename "$deb") depends on $dep, which tests/vm/arm64/packages.txt does not list"
    done
  done
  printf '%s\n' "$list" | paste -sd, -
}

# Writes the ext4 image $1 (raw, sparse) of a fresh root filesystem with the packages $2
# (comma-separated), the module subset $A64_MODTREE and the first-boot stage script.
a64_make_rootfs() {
  local img=$1 pkgs=$2 dir="$A64_TMP/rootfs"
  command -v mmdebstrap > /dev/null || a64_die "mmdebstrap missing: apt-get install mmdebstrap"
  command -v mke2fs > /dev/null || a64_die "mke2fs missing: apt-get install e2fsprogs"
  rm -rf "$dir"
  echo "arm64-test: mmdebstrap --variant=extract --architectures=arm64 bookworm ($(echo "$pkgs" | tr ',' '\n' | wc -l) packages named)" >&2
  mmdebstrap --variant=extract --architectures=arm64 --mode=root --skip=check/qemu \
    --skip=cleanup/apt/cache --setup-hook=/usr/share/mmdebstrap/hooks/merged-usr/setup00.sh \
    --include='?essential' --include="$pkgs" bookworm "$dir" > "$A64_TMP/mmdebstrap.log" 2>&1 ||
    { tail -n 30 "$A64_TMP/mmdebstrap.log" >&2; a64_die "mmdebstrap failed (log above)"; }
  [ -L "$dir/bin" ] || a64_die "mmdebstrap made no merged /usr (/bin is not a symlink)"
  ls "$dir"/var/cache/apt/archives/*.deb > /dev/null 2>&1 || a64_die "mmdebstrap kept no .debs"
  cp -a "$A64_MODTREE/lib/modules" "$dir/usr/lib/"
  echo chromocap-arm64 > "$dir/etc/hostname"
  printf '127.0.0.1\tlocalhost\n127.0.1.1\tchromocap-arm64\n' > "$dir/etc/hosts"
  echo '/dev/vda / ext4 rw,errors=remount-ro 0 1' > "$dir/etc/fstab"
  : > "$dir/etc/machine-id"
  rm -f "$img"
  mke2fs -q -t ext4 -L chromocap-root -d "$dir" "$img" "${A64_DISK_MB}M" > /dev/null || a64_die "mke2fs -d failed"
  rm -rf "$dir"
}
