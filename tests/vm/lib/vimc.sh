# Sourced by run-vm-test.sh for --with-vimc. Debian does not build vimc (the virtual media
# controller camera libcamera's vimc pipeline drives), so build it once out of tree from
# linux-source-6.1 against the matching linux-headers, into the cached kernel's
# lib/modules/<kver>/extra, and depmod. Cached beside the kernel; .vimc-complete last.

vm_build_vimc() {
  local dir; dir=$(dirname "$VM_KROOT")
  local mod="$VM_KROOT/lib/modules/$VM_KVER/extra/vimc.ko"
  [ -f "$dir/.vimc-complete" ] && [ -f "$mod" ] && return 0
  command -v make >/dev/null && command -v gcc >/dev/null || vm_die "building vimc needs make and gcc"
  echo "run-vm-test: building vimc for $VM_KVER (once)" >&2
  # Kbuild cannot handle a space in a path (make splits words), and the cache may live in a
  # checkout at "/tmp/a b": build in a fresh directory of our own and copy the module back.
  local work; work=$(mktemp -d /var/tmp/chromocap-vimc.XXXXXX) || vm_die "mktemp for the vimc build"
  mkdir -p "$work/dl" "$work/root"
  local common=${VM_KVER%-amd64}-common
  local kbuild; kbuild=$(apt-cache depends "linux-headers-$VM_KVER" | awk '/Depends: linux-kbuild-/ { print $2; exit }')
  (cd "$work/dl" && apt-get download "linux-headers-$VM_KVER" "linux-headers-$common" "$kbuild" linux-source-6.1 \
      >/dev/null 2>&1) || vm_die "apt-get download of the kernel headers/source for vimc failed"
  local deb
  for deb in "$work"/dl/*.deb; do dpkg-deb -x "$deb" "$work/root" || vm_die "dpkg-deb -x $deb"; done
  local hdr="$work/root/usr/src/linux-headers-$VM_KVER"
  # The arch headers' Makefile includes the common tree by its absolute /usr/src path.
  sed -i "s|/usr/src/linux-headers-$common|$work/root/usr/src/linux-headers-$common|g" "$hdr/Makefile"
  mkdir -p "$work/src"
  tar -xJf "$work"/root/usr/src/linux-source-6.1.tar.xz -C "$work/src" --strip-components=1 \
      linux-source-6.1/drivers/media/test-drivers/vimc || vm_die "vimc sources not in linux-source-6.1"
  local src="$work/src/drivers/media/test-drivers/vimc"
  make -s -C "$hdr" M="$src" CONFIG_VIDEO_VIMC=m modules >"$work/build.log" 2>&1 ||
    { tail -20 "$work/build.log" >&2; { cp "$work/build.log" "$dir/vimc-build.log"; vm_die "vimc build failed (log: $dir/vimc-build.log)"; }; }
  mkdir -p "$(dirname "$mod")"
  cp "$src/vimc.ko" "$mod"
  depmod -b "$VM_KROOT" "$VM_KVER" || vm_die "depmod -b after adding vimc failed"
  cp "$work/build.log" "$dir/vimc-build.log"
  rm -rf "$work"
  touch "$dir/.vimc-complete"
}
