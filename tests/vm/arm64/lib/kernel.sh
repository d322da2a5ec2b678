# Sourced by run-arm64-test.sh. Prepares, once per kernel version, Debian's arm64 kernel under
# $A64_CACHE/kernel/<package>/:
#   vmlinuz                 the kernel qemu boots (-kernel)
#   modules/lib/modules/<kver>/  the modules the test needs and what they depend on (modprobe
#                           --show-depends), with modules.dep from depmod -b: copied into the
#                           root filesystem (the whole tree is 292 MB, this subset ~10 MB)
#   initramfs.cpio.gz       Debian's arm64 static busybox, the root-disk and 9p modules and
#                           lib/init.sh as /init
#   .complete               written last (a stamp of this file and init.sh): a half-built or
#                           stale cache is rebuilt, never used
# Needs no arm64 code to run on the host: the .debs are unpacked with dpkg-deb, depmod and
# modprobe --show-depends read the module files, cpio packs them.

a64_die() { echo "arm64-test: FAIL: $*" >&2; exit 1; }

# The modules chromocap's test boot loads (vivid in, dummy_hcd + libcomposite + usb_f_hid for
# the gadget, usbhid/hid-generic/evdev on the host side, vcan + can-raw), what the initramfs
# needs for the root disk and the 9p share, and what systemd and udev ask for at boot.
A64_MODULES="virtio_pci virtio_blk ext4 9pnet_virtio 9p vivid vcan can_raw can_bcm dummy_hcd
 libcomposite usb_f_hid usbhid hid_generic evdev uinput autofs4 configfs"
A64_INITRAMFS_MODULES="virtio_pci virtio_blk ext4 9pnet_virtio 9p"

# The package linux-image-arm64 depends on now (its ABI number moves with security updates).
a64_resolve_kernel_pkg() {
  if [ -n "${CHROMOCAP_ARM64_KERNEL_PKG:-}" ]; then echo "$CHROMOCAP_ARM64_KERNEL_PKG"; return; fi
  apt-cache depends linux-image-arm64:arm64 2>/dev/null |
    awk '/Depends: linux-image-[0-9]/ { sub(/:arm64$/, "", $2); print $2; exit }'
}

# Copies module $2 and its dependencies from tree $1 (kver $3) into tree $4, keeping paths.
a64_copy_module() {
  local from=$1 m=$2 kver=$3 to=$4 line ko rel
  modprobe -d "$from" -S "$kver" --show-depends "$m" > "$A64_TMP/deps" ||
    a64_die "module $m not in the arm64 kernel $kver"
  while IFS= read -r line; do
    # "insmod <path> [params]": the path may hold spaces, so cut at its .ko suffix.
    ko=$(printf '%s\n' "$line" | sed -n 's/^insmod \(.*\.ko\(\.[a-z]*\)\{0,1\}\)\( .*\)\{0,1\}$/\1/p')
    [ -n "$ko" ] || continue
    rel=${ko#"$from"/}
    mkdir -p "$to/$(dirname "$rel")"
    cp "$ko" "$to/$rel"
  done < "$A64_TMP/deps"
}

# Sets A64_KVER, A64_KDIR, A64_VMLINUZ, A64_INITRAMFS, A64_MODTREE.
a64_prepare_kernel() {
  command -v depmod > /dev/null || a64_die "depmod missing: apt-get install kmod"
  command -v cpio > /dev/null || a64_die "cpio missing: apt-get install cpio"
  dpkg --print-foreign-architectures | grep -qx arm64 || {
    echo "arm64-test: adding the foreign architecture arm64 (dpkg --add-architecture arm64)" >&2
    dpkg --add-architecture arm64 && apt-get update -qq || a64_die "dpkg --add-architecture arm64 / apt-get update failed"
  }
  local pkg; pkg=$(a64_resolve_kernel_pkg)
  [ -n "$pkg" ] || a64_die "cannot resolve the arm64 kernel (apt-cache depends linux-image-arm64:arm64; apt-get update?)"
  A64_KVER=${pkg#linux-image-}
  A64_KDIR="$A64_CACHE/kernel/$pkg"
  A64_VMLINUZ="$A64_KDIR/vmlinuz"
  A64_INITRAMFS="$A64_KDIR/initramfs.cpio.gz"
  A64_MODTREE="$A64_KDIR/modules"
  local stamp; stamp=$(cat "$A64_LIB/kernel.sh" "$A64_LIB/init.sh" | sha256sum | cut -c1-16)
  [ -f "$A64_KDIR/.complete" ] && [ "$(cat "$A64_KDIR/.complete")" = "$stamp" ] && return 0
  echo "arm64-test: preparing $pkg and the busybox initramfs in $A64_KDIR" >&2
  rm -rf "$A64_KDIR"; mkdir -p "$A64_KDIR/dl"
  # apt-get download drops privileges to _apt, which may not write a directory under /root.
  (cd "$A64_KDIR/dl" && apt-get download -o APT::Sandbox::User=root "$pkg:arm64" busybox-static:arm64 > dl.log 2>&1) ||
    { cat "$A64_KDIR/dl/dl.log" >&2; a64_die "apt-get download $pkg:arm64 busybox-static:arm64 failed (is Debian's archive reachable?)"; }
  local full="$A64_KDIR/full" bb="$A64_KDIR/busybox"
  dpkg-deb -x "$A64_KDIR"/dl/linux-image-*.deb "$full" || a64_die "dpkg-deb -x $pkg failed"
  dpkg-deb -x "$A64_KDIR"/dl/busybox-static_*.deb "$bb" || a64_die "dpkg-deb -x busybox-static failed"
  depmod -b "$full" "$A64_KVER" || a64_die "depmod -b on the arm64 modules failed"
  cp "$full/boot/vmlinuz-$A64_KVER" "$A64_VMLINUZ"
  local m mdir="$A64_MODTREE/lib/modules/$A64_KVER"
  mkdir -p "$mdir"
  for m in $A64_MODULES; do a64_copy_module "$full" "$m" "$A64_KVER" "$A64_MODTREE"; done
  cp "$full/lib/modules/$A64_KVER"/modules.{order,builtin,builtin.modinfo} "$mdir/"
  depmod -b "$A64_MODTREE" "$A64_KVER" || a64_die "depmod -b on the module subset failed"

  local stage="$A64_KDIR/initramfs"
  mkdir -p "$stage"/{bin,proc,sys,dev,newroot,out,modules}
  cp "$bb/bin/busybox" "$stage/bin/busybox"
  ln -s busybox "$stage/bin/sh"
  : > "$stage/modules.order"
  for m in $A64_INITRAMFS_MODULES; do
    modprobe -d "$full" -S "$A64_KVER" --show-depends "$m" | while IFS= read -r line; do
      ko=$(printf '%s\n' "$line" | sed -n 's/^insmod \(.*\.ko\(\.[a-z]*\)\{0,1\}\)\( .*\)\{0,1\}$/\1/p')
      [ -n "$ko" ] || continue
      grep -qx "$(basename "$ko")" "$stage/modules.order" && continue
      cp "$ko" "$stage/modules/"
      basename "$ko" >> "$stage/modules.order"
    done
  done
  cp "$A64_LIB/init.sh" "$stage/init"; chmod +x "$stage/init"
  (cd "$stage" && find . | cpio -o -H newc --quiet | gzip -1) > "$A64_INITRAMFS"
  rm -rf "$full" "$bb" "$stage" "$A64_KDIR/dl"
  echo "$stamp" > "$A64_KDIR/.complete"
}
