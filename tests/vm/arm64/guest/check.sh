#!/bin/bash
# chromocap-arm64-check.service (test only, after chromocapd): proves in the guest that the
# packaged units came up by themselves and reads the poses back; the host checks the poses'
# content (tests/vm/arm64/run-arm64-test.sh, with tests/vm/e2e's tools). Everything goes to the
# host's run directory over 9p; the console gets one marker line with the run's token:
#   CHROMOCAP-ARM64-RESULT <token> GUEST-DONE   or   ... FAIL <why>
# and the VM powers off either way.
set -uo pipefail
run=/run/chromocap-arm64
out=/mnt/chromocap-out
reads=15   # vendor reports chromocap-host reads
poses=40   # poses chromocapd tracks before the test stops it
token=$(tr ' ' '\n' < /proc/cmdline | sed -n 's/^chromocap.token=//p')
say() { echo "chromocap-arm64-check: $*"; }
collect() {
  journalctl -b --no-pager -o short-monotonic > "$out/journal.txt" 2>&1
  systemctl status --no-pager --full chromocap-setup chromocapd chromocap-arm64-feed > "$out/status.txt" 2>&1
  systemctl list-units --no-pager --failed > "$out/failed-units.txt" 2>&1
  cp -f /var/lib/chromocap/tracker.jsonl "$run"/*.log "$run"/*.err "$out/" 2> /dev/null
}
finish() {
  echo "CHROMOCAP-ARM64-RESULT $token $*" > /dev/console
  sync
  systemctl poweroff --no-block
  exit 0
}
fail() { say "FAIL: $*"; collect; finish "FAIL $*"; }

modprobe 9pnet_virtio && modprobe 9p || finish "FAIL modprobe 9p"
mkdir -p "$out"
mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000 out "$out" || finish "FAIL mount the 9p share"
uname -a > "$out/uname.txt"

[ -e "$run/feed.failed" ] && fail "the frame feed: $(cat "$run/feed.failed")"
# 1. The appliance came up by itself: both units active, chromocapd a Type=notify service that
# systemd counts as started (so it sent READY=1), never restarted.
for u in chromocap-setup.service chromocapd.service; do
  state=$(systemctl show -p ActiveState --value "$u")
  [ "$state" = active ] || fail "$u is $state, not active"
  [ "$(systemctl is-enabled "$u")" = enabled ] || fail "$u is not enabled (the package's postinst enables it)"
done
[ "$(systemctl show -p Type --value chromocapd)" = notify ] || fail "chromocapd.service is not Type=notify"
[ "$(systemctl show -p NRestarts --value chromocapd)" = 0 ] || fail "chromocapd was restarted (NRestarts $(systemctl show -p NRestarts --value chromocapd))"
[ "$(systemctl show -p User --value chromocapd)" = chromocap ] || fail "chromocapd does not run as user chromocap"
pid=$(systemctl show -p MainPID --value chromocapd)
[ "$(stat -c %U "/proc/$pid")" = chromocap ] || fail "chromocapd's process $pid is not the chromocap user's"
say "chromocap-setup and chromocapd active by themselves (Type=notify, READY=1; pid $pid, user chromocap): $(systemctl show -p StatusText --value chromocapd)"
ls -l /run/chromocap/ > "$out/run-chromocap.txt"
[ "$(cat /sys/class/udc/*/state 2> /dev/null | head -n 1)" = configured ] ||
  fail "the UDC is not configured: $(ls /sys/class/udc) $(cat /sys/class/udc/*/state 2> /dev/null)"

# 2. The host side of dummy_hcd: hid-generic bound the gadget's three interfaces.
for i in $(seq 1 1200); do
  [ "$(ls /sys/bus/hid/drivers/hid-generic 2> /dev/null | grep -c ':1209:0001\.')" -ge 3 ] && break
  sleep 0.1
done
bound=$(ls /sys/bus/hid/drivers/hid-generic 2> /dev/null | grep -c ':1209:0001\.' || true)
[ "$bound" -ge 3 ] || fail "hid-generic bound $bound of the gadget's 3 interfaces"
ls /dev/hidraw* > "$out/hidraw.txt"
say "hid-generic bound the gadget's $bound interfaces: $(echo /dev/hidraw*)"
# The gamepad's raw reports from its hidraw node, as a host program would read them.
for h in /sys/class/hidraw/hidraw*; do
  if [ "$(od -An -tx1 -N4 "$h/device/report_descriptor" 2> /dev/null | tr -d " ")" = 05010905 ]; then
    gamepad=/dev/$(basename "$h")
  fi
done
[ -n "${gamepad:-}" ] || fail "no hidraw node with a gamepad report descriptor"
timeout 20 head -c 400 "$gamepad" > "$out/gamepad.raw" 2> /dev/null
say "read $(stat -c %s "$out/gamepad.raw") bytes of gamepad reports from $gamepad"

# 3. The vendor pose report over libusb, by the packaged desktop client.
chromocap-host --count "$reads" --idle-ms 120000 -o "$out/host.jsonl" 2> "$out/host.err" ||
  fail "chromocap-host exited with $? before reading $reads reports: $(tail -n 3 "$out/host.err")"
say "chromocap-host read $(wc -l < "$out/host.jsonl") vendor reports"

# 4. Enough tracked poses, then a clean stop (every sink gets the neutral pose).
for i in $(seq 1 3000); do
  [ "$(wc -l < /var/lib/chromocap/tracker.jsonl 2> /dev/null || echo 0)" -ge "$poses" ] && break
  sleep 0.1
done
[ "$(wc -l < /var/lib/chromocap/tracker.jsonl)" -ge "$poses" ] || fail "chromocapd wrote fewer than $poses poses"
systemctl stop chromocapd.service || fail "systemctl stop chromocapd"
[ "$(systemctl show -p Result --value chromocapd)" = success ] ||
  fail "chromocapd stopped with result $(systemctl show -p Result --value chromocapd)"
sleep 0.5
kill -TERM "$(cat "$run/candump.pid")"  # candump flushes its log on SIGTERM
sleep 0.5
collect
say "chromocapd tracked $(($(wc -l < "$out/tracker.jsonl") - 1)) poses and stopped; $(wc -l < "$out/can.log") CAN frames"
finish GUEST-DONE
