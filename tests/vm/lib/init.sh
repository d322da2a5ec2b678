#!/bin/sh
# The guest's /init (busybox). Mounts the host's root (9p, read-only) and the run's output
# directory (9p, writable), makes a usable chroot on top of it, runs the guest script there
# and prints the verdict on the serial console. The exit status never reaches qemu, so the
# host looks for the marker line "CHROMOCAP-VM-RESULT <token> PASS".
B=/bin/busybox
$B mount -t proc proc /proc
$B mount -t sysfs sys /sys
$B mount -t devtmpfs dev /dev

arg() { for w in $($B cat /proc/cmdline); do case $w in "$1"=*) echo "${w#*=}";; esac; done; }
RUN=$(arg chromocap.run)
OUT=$(arg chromocap.out)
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
$B mount -t 9p -o trans=virtio,version=9p2000.L,ro,cache=loose,msize=512000 hostroot $H ||
  verdict "FAIL mount-hostroot"
$B mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000 out "$H$OUT" || verdict "FAIL mount-out"
$B mount -t proc proc $H/proc
$B mount -t sysfs sys $H/sys
$B mount -t devtmpfs dev $H/dev
$B mkdir -p $H/dev/pts $H/dev/shm
$B mount -t devpts devpts $H/dev/pts
$B mount -t tmpfs shm $H/dev/shm
for d in /tmp /run /var/tmp /root; do $B mount -t tmpfs tmp "$H$d"; done
$B mount -t configfs configfs $H/sys/kernel/config 2>/dev/null
$B mount -t debugfs debugfs $H/sys/kernel/debug 2>/dev/null
$B mkdir -p $H/run/udev/data
# Kernel-requested modules (request_module) run the usermode helper in the initramfs; send
# them to the host's kmod inside the chroot, reading the VM kernel's module tree.
echo "/bin/vm-modprobe" > /proc/sys/kernel/modprobe
{ echo '#!/bin/sh'; echo "exec /bin/busybox chroot $H $OUT/bin/modprobe \"\$@\""; } > /bin/vm-modprobe
$B chmod +x /bin/vm-modprobe
$B hostname chromocap-vm

$B chroot $H /bin/bash "$RUN"
rc=$?
if [ $rc -eq 0 ]; then verdict PASS; else verdict "FAIL rc=$rc"; fi
