#!/bin/sh
# The second boot (run by lib/init.sh in a chroot of the disk, in the VM, on a copy-on-write
# layer over the configured base image): installs the chromocap .debs under test as a user
# would (`dpkg --install`, whose postinst creates the service user and enables both units),
# then the test's own pieces: vivid/dummy_hcd/vcan loaded at boot, the configuration that
# points the packaged service at them, the frames and database, and the test units.
set -eu
in=/mnt/chromocap-out
echo "stage-app: dpkg --install $(cd "$in/debs" && echo *.deb)"
dpkg --install "$in"/debs/*.deb
if dpkg --audit | grep .; then echo "stage-app: dpkg --audit is not clean"; exit 1; fi
for u in chromocap-setup.service chromocapd.service; do
  [ "$(systemctl is-enabled "$u")" = enabled ] || { echo "stage-app: the package did not enable $u"; exit 1; }
done
getent passwd chromocap > /dev/null || { echo "stage-app: the package created no user chromocap"; exit 1; }

g=$in/guest
install -m 0644 "$g/chromocapd.conf" /etc/chromocap/chromocapd.conf
install -m 0644 "$g/default-chromocap" /etc/default/chromocap
install -m 0644 "$g/modules-load.conf" /etc/modules-load.d/chromocap-arm64-test.conf
install -m 0644 "$g/modprobe.conf" /etc/modprobe.d/chromocap-arm64-test.conf
install -d /usr/local/lib/chromocap-test /usr/local/share/chromocap-test
install -m 0755 "$g/feed.sh" "$g/check.sh" /usr/local/lib/chromocap-test/
install -m 0644 "$in/assets/e2e.chromodb" "$in/assets/colours.txt" "$in/assets/frames.rgb" /usr/local/share/chromocap-test/
for u in chromocap-arm64-vcan chromocap-arm64-feed chromocap-arm64-check; do
  install -m 0644 "$g/$u.service" /etc/systemd/system/
  systemctl enable "$u.service"
done
echo "stage-app: chromocap $(dpkg-query -W -f '${Version} ${Architecture}' chromocap) installed"
