#!/bin/sh
# The first boot of a fresh image (run by lib/init.sh in a chroot of the disk, in the VM):
# Debian's own second stage, as mmdebstrap does it for a native chroot. Every package that
# mmdebstrap --variant=extract unpacked on the host is installed with dpkg, so its maintainer
# scripts run here, natively. Then the image is trimmed and the disk left clean.
set -eu
cd /var/cache/apt/archives
echo "stage-base: dpkg --install of $(ls ./*.deb | wc -l) packages"
# As mmdebstrap's own "essential" step: everything at once, dependencies forced (the order is
# dpkg's; all of them are unpacked before any is configured). --force-unsafe-io: no fsync per
# file, which costs much under emulation (the disk is written back when the VM powers off).
dpkg --install --force-depends --force-unsafe-io ./*.deb > /mnt/chromocap-out/dpkg-base.log 2>&1 ||
  { tail -n 40 /mnt/chromocap-out/dpkg-base.log; exit 1; }
dpkg --configure -a
# Nothing may be left half-installed or with broken dependencies.
if dpkg --audit | grep .; then echo "stage-base: dpkg --audit is not clean"; exit 1; fi
rm -f ./*.deb
# A small, quiet boot: no getty on the serial line (the test prints there), no timers.
systemctl mask serial-getty@ttyAMA0.service getty@tty1.service apt-daily.timer apt-daily-upgrade.timer \
  e2scrub_all.timer fstrim.timer systemd-timesyncd.service 2> /dev/null || true
systemctl set-default multi-user.target
echo "stage-base: $(dpkg -l | grep -c '^ii') packages installed"
