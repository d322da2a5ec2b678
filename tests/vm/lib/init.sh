#!/bin/sh
# The guest's /init (busybox). Mounts the host's root (9p, read-only) and the run's output
# directory (9p, writable), makes a usable chroot on top of it, runs the guest script there
# and prints the verdict on the serial console. The exit status never reaches qemu, so the
# host looks for the marker line "CHROMOCAP-VM-RESULT <token> PASS".
#
# Paths: the chroot gets tmpfs on /tmp, /run, /var/tmp, /root and /dev/shm, which would hide a
# checkout or build tree living there (a clone in /tmp/x or /root/y). So the host's root is
# also kept, before any tmpfs goes on, at /raw — a fixed path outside the chroot that nothing
# hides — and every path listed in the run directory's vm.paths (the checkout, the build
# tree, the VM cache, the script's folder, the directories of absolute arguments) is bound
# from /raw back onto the same path inside the chroot. Paths stay identical on host and guest
# (RPATHs, generator-expression arguments and messages need no mapping). No path travels on
# the kernel command line (it splits on spaces): the host writes them, one per line, to
# vm.paths in the "out" share, whose first line is the run directory's host path.
B=/bin/busybox
$B mount -t proc proc /proc
$B mount -t sysfs sys /sys
$B mount -t devtmpfs dev /dev

arg() { for w in $($B cat /proc/cmdline); do case $w in "$1"=*) echo "${w#*=}";; esac; done; }
TOKEN=$(arg chromocap.token)

verdict() {
  echo "CHROMOCAP-VM-RESULT $TOKEN $1"
  $B sync
  $B reboot -f
}

for m in $($B cat /modules.order); do
  $B insmod "/modules/$m" || { echo "init: insmod $m failed"; verdict "FAIL insmod-$m"; }
done
# virtio devices probe asynchronously; wait (bounded) for the 9p channels to appear.
i=0
until $B grep -q hostroot /sys/bus/virtio/drivers/9pnet_virtio/*/mount_tag 2>/dev/null; do
  i=$((i + 1)); [ $i -gt 200 ] && verdict "FAIL no-9p-device"; $B usleep 50000
done
H=/host
$B mkdir -p /raw /out
$B mount -t 9p -o trans=virtio,version=9p2000.L,ro,cache=loose,msize=512000 hostroot $H ||
  verdict "FAIL mount-hostroot"
$B mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000 out /out || verdict "FAIL mount-out"
[ -f /out/vm.paths ] || verdict "FAIL no-vm.paths"
OUT=$($B head -n 1 /out/vm.paths)
[ -n "$OUT" ] || verdict "FAIL empty-vm.paths"
# /raw: the host's root as shared, before tmpfs covers parts of it (mounts are private here:
# nothing mounted below $H later appears below /raw).
$B mount -o bind $H /raw || verdict "FAIL bind-raw"
$B mount -t proc proc $H/proc
$B mount -t sysfs sys $H/sys
$B mount -t devtmpfs dev $H/dev
$B mkdir -p $H/dev/pts $H/dev/shm
$B mount -t devpts devpts $H/dev/pts
$B mount -t tmpfs shm $H/dev/shm
for d in /tmp /run /var/tmp /root; do $B mount -t tmpfs tmp "$H$d"; done
# The listed paths (shortest first, so a nested one is bound after its parent), then the
# writable run directory on top.
$B tail -n +2 /out/vm.paths | while IFS= read -r p; do
  [ -n "$p" ] && [ -d "/raw$p" ] || continue
  [ -d "$H$p" ] || $B mkdir -p "$H$p" || { echo "init: cannot create $p in the chroot"; continue; }
  $B mount -o bind "/raw$p" "$H$p" || echo "init: cannot bind $p"
done
[ -d "$H$OUT" ] || $B mkdir -p "$H$OUT" || verdict "FAIL mkdir-out"
$B mount -o bind /out "$H$OUT" || verdict "FAIL bind-out"
$B mount -t configfs configfs $H/sys/kernel/config 2>/dev/null
$B mount -t debugfs debugfs $H/sys/kernel/debug 2>/dev/null
$B mkdir -p $H/run/udev/data
# Kernel-requested modules (request_module) run the usermode helper in the initramfs; send
# them to the host's kmod inside the chroot, reading the VM kernel's module tree. The wrapper
# reads the run directory from /out/vm.paths, so no path is pasted into its text.
echo "/bin/vm-modprobe" > /proc/sys/kernel/modprobe
$B cat > /bin/vm-modprobe <<'MOD'
#!/bin/sh
exec /bin/busybox chroot /host "$(/bin/busybox head -n 1 /out/vm.paths)/bin/modprobe" "$@"
MOD
$B chmod +x /bin/vm-modprobe
$B hostname chromocap-vm

$B chroot $H /bin/bash "$OUT/run.sh"
rc=$?
if [ $rc -eq 0 ]; then verdict PASS; else verdict "FAIL rc=$rc"; fi
