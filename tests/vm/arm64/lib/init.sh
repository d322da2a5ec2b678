#!/bin/sh
# /init of the arm64 guest's initramfs (Debian's static busybox). Loads the root-disk and 9p
# modules, mounts the root filesystem (/dev/vda, ext4) and then, by chromocap.stage= on the
# kernel command line:
#   run   mounts the host's run directory (9p tag "out") at /mnt/chromocap-out, runs its
#         stage.sh in a chroot of the disk (the first-boot configuration: dpkg's maintainer
#         scripts run natively here, as arm64 code on the emulated CPU), prints
#         "CHROMOCAP-ARM64-RESULT <token> PASS|FAIL ..." and powers off;
#   boot  hands the disk to systemd (switch_root to /sbin/init): the appliance boots as on a
#         board, and the test units in the image do the rest.
B=/bin/busybox
$B mount -t proc proc /proc
$B mount -t sysfs sys /sys
$B mount -t devtmpfs dev /dev
arg() { for w in $($B cat /proc/cmdline); do case $w in "$1"=*) echo "${w#*=}";; esac; done; }
TOKEN=$(arg chromocap.token)
STAGE=$(arg chromocap.stage)
verdict() {
  echo "CHROMOCAP-ARM64-RESULT $TOKEN $1"
  $B sync
  $B umount /newroot/mnt/chromocap-out /newroot/dev/pts /newroot/dev /newroot/sys /newroot/proc /newroot 2> /dev/null
  $B poweroff -f
}
for m in $($B cat /modules.order); do
  $B insmod "/modules/$m" || verdict "FAIL insmod-$m"
done
i=0
until [ -b /dev/vda ]; do i=$((i + 1)); [ $i -gt 200 ] && verdict "FAIL no-/dev/vda"; $B usleep 50000; done
$B mount -t ext4 -o rw,nobarrier,commit=30 /dev/vda /newroot || verdict "FAIL mount-root"

case $STAGE in
run)
  i=0
  until $B grep -qs out /sys/bus/virtio/drivers/9pnet_virtio/*/mount_tag; do
    i=$((i + 1)); [ $i -gt 200 ] && verdict "FAIL no-9p-device"; $B usleep 50000
  done
  $B mkdir -p /newroot/mnt/chromocap-out
  $B mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000 out /newroot/mnt/chromocap-out || verdict "FAIL mount-out"
  $B mount -t proc proc /newroot/proc
  $B mount -t sysfs sys /newroot/sys
  $B mount -t devtmpfs dev /newroot/dev
  $B mkdir -p /newroot/dev/pts
  $B mount -t devpts devpts /newroot/dev/pts
  $B hostname chromocap-arm64
  $B chroot /newroot /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 \
    DEBIAN_FRONTEND=noninteractive /bin/sh /mnt/chromocap-out/stage.sh
  rc=$?
  [ $rc -eq 0 ] && verdict "PASS" || verdict "FAIL stage.sh exited $rc"
  ;;
boot)
  $B mount --move /proc /newroot/proc
  $B mount --move /sys /newroot/sys
  $B mount --move /dev /newroot/dev
  exec $B switch_root /newroot /sbin/init
  ;;
*)
  verdict "FAIL unknown chromocap.stage '$STAGE'"
  ;;
esac
