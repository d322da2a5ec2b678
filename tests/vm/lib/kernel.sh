# Sourced by run-vm-test.sh. Prepares (once, cached) the stock Debian 12 kernel and the
# busybox initramfs that boots it. Everything lands under $VM_CACHE/<kernel package>_<version>/:
#   root/boot/vmlinuz-<kver>      the kernel
#   root/lib/modules/<kver>/      its modules, with modules.dep from depmod -b
#   initramfs.cpio.gz             busybox + the 9p modules + lib/init.sh
#   .complete                     written last: a half-built cache is rebuilt, never used
# Concurrent runs (ctest -j) serialise on a flock of $VM_CACHE/.lock.

vm_die() { echo "run-vm-test: FAIL: $*" >&2; exit 1; }

# The kernel package that linux-image-amd64 currently depends on (its ABI number changes
# with security updates), e.g. linux-image-6.1.0-58-amd64. CHROMOCAP_VM_KERNEL_PKG overrides.
vm_resolve_kernel_pkg() {
  if [ -n "${CHROMOCAP_VM_KERNEL_PKG:-}" ]; then echo "$CHROMOCAP_VM_KERNEL_PKG"; return; fi
  apt-cache depends linux-image-amd64 2>/dev/null |
    awk '/Depends: linux-image-[0-9]/ { print $2; exit }'
}

vm_build_initramfs() {  # $1 = kernel root, $2 = kver, $3 = output .cpio.gz
  local kroot=$1 kver=$2 out=$3 stage
  stage=$(mktemp -d "$VM_CACHE/initramfs.XXXXXX")
  mkdir -p "$stage"/{bin,sbin,proc,sys,dev,host,modules,tmp}
  cp /bin/busybox "$stage/bin/busybox" 2>/dev/null || cp /usr/bin/busybox "$stage/bin/busybox"
  ldd "$stage/bin/busybox" >/dev/null 2>&1 &&
    vm_die "/bin/busybox is dynamically linked: apt-get install busybox-static"
  # Only `sh` is linked: busybox runs its other applets as `busybox <applet>` (and `busybox`
  # is in its own applet list, so it must not be symlinked to itself).
  ln -s busybox "$stage/bin/sh"
  : > "$stage/modules.order"
  local m line
  for m in virtio_pci 9pnet_virtio 9p; do
    modprobe -d "$kroot" -S "$kver" --show-depends "$m" | while IFS= read -r line; do
      # "insmod <path> [params]": the path may hold spaces (a checkout in "/tmp/a b"), so
      # take it up to its .ko suffix rather than splitting the line into words.
      local ko; ko=$(printf '%s\n' "$line" | sed -n 's/^insmod \(.*\.ko\(\.[a-z]*\)\{0,1\}\)\( .*\)\{0,1\}$/\1/p')
      [ -n "$ko" ] || continue
      local base; base=$(basename "$ko")
      grep -qx "$base" "$stage/modules.order" && continue
      cp "$ko" "$stage/modules/$base"
      echo "$base" >> "$stage/modules.order"
    done
  done
  cp "$VM_LIB/init.sh" "$stage/init"
  chmod +x "$stage/init"
  (cd "$stage" && find . | cpio -o -H newc --quiet | gzip -1) > "$out.tmp"
  mv "$out.tmp" "$out"
  rm -rf "$stage"
}

# Sets VM_KVER, VM_KROOT, VM_KERNEL, VM_INITRAMFS.
vm_prepare_kernel() {
  command -v qemu-system-x86_64 >/dev/null || vm_die "qemu-system-x86_64 missing: apt-get install qemu-system-x86"
  command -v depmod >/dev/null || vm_die "depmod missing: apt-get install kmod"
  command -v cpio >/dev/null || vm_die "cpio missing: apt-get install cpio"
  [ -x /bin/busybox ] || vm_die "busybox missing: apt-get install busybox-static"
  local pkg; pkg=$(vm_resolve_kernel_pkg)
  [ -n "$pkg" ] || vm_die "cannot resolve the kernel package (apt-cache depends linux-image-amd64)"
  VM_KVER=${pkg#linux-image-}
  local dir="$VM_CACHE/$pkg"
  VM_KROOT="$dir/root"
  VM_KERNEL="$VM_KROOT/boot/vmlinuz-$VM_KVER"
  VM_INITRAMFS="$dir/initramfs.cpio.gz"
  mkdir -p "$VM_CACHE"
  exec 9>"$VM_CACHE/.lock"
  flock 9
  # The initramfs is rebuilt when init.sh changes, so the cache never hides a harness edit.
  local stamp; stamp=$(sha256sum "$VM_LIB/init.sh" "$VM_LIB/kernel.sh" | sha256sum | cut -c1-16)
  if [ ! -f "$dir/.complete" ] || [ "$(cat "$dir/.complete")" != "$stamp" ]; then
    echo "run-vm-test: preparing $pkg in $dir" >&2
    if [ ! -f "$VM_KERNEL" ] || [ ! -f "$VM_KROOT/lib/modules/$VM_KVER/modules.dep" ]; then
      rm -rf "$dir"; mkdir -p "$dir/dl"
      (cd "$dir/dl" && apt-get download "$pkg" >/dev/null 2>&1) ||
        vm_die "apt-get download $pkg failed (is the Debian archive reachable?)"
      dpkg-deb -x "$dir"/dl/*.deb "$VM_KROOT" || vm_die "dpkg-deb -x failed"
      rm -rf "$dir/dl"
      depmod -b "$VM_KROOT" "$VM_KVER" || vm_die "depmod -b failed"
    fi
    vm_build_initramfs "$VM_KROOT" "$VM_KVER" "$VM_INITRAMFS"
    echo "$stamp" > "$dir/.complete"
  fi
  flock -u 9
  [ -f "$VM_KERNEL" ] || vm_die "kernel $VM_KERNEL missing after preparation"
}
