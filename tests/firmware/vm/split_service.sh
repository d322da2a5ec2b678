#!/bin/bash
# VM: the appliance split as chromocap-setup.service and chromocapd.service run it (issue 10
# point 2), on dummy_hcd. As root, chromocap-gadget creates the HID gadget, hands its nodes to
# a group and links them; then chromocapd runs as an unprivileged user in that group only,
# with no capabilities, writing the reports through the links; the libusb host client on the
# dummy_hcd host side reads the tracked poses back. Without the group the daemon is refused
# with a message naming the node it could not open. SIGTERM: the last report is the neutral one. `down` removes
# the gadget.
# Args: <chromocap-gadget> <chromocapd> <chromocap-host> <database>
source "$CHROMOCAP_VM_LIB/guest.sh"
gadget=$1 daemon=$2 host=$3 db=$4
out=$CHROMOCAP_VM_OUT
# The links where the service finds them (the guest's /run is a tmpfs; the run directory is 0700).
links=/run/chromocap
for m in dummy_hcd libcomposite usb_f_hid usbhid hid_generic; do vm_modprobe $m; done
mountpoint -q /sys/kernel/config || mount -t configfs configfs /sys/kernel/config || vm_fail "mount configfs"

group=video
gid=$(getent group $group | cut -d: -f3)
[ -n "$gid" ] || vm_fail "no group $group on this machine"
"$gadget" up --group $group --links "$links" > gadget.log 2>&1 || { cat gadget.log; vm_fail "chromocap-gadget up"; }
cat gadget.log
for f in gamepad mouse pose; do
  node=$(readlink "$links/hid-$f") || vm_fail "no link hid-$f"
  [ "$(stat -c %G:%a "$node")" = "$group:660" ] || vm_fail "$node is $(stat -c %U:%G:%a "$node"), want root:$group 0660"
done
vm_log "gadget up, nodes handed to group $group: $(ls -l "$links" | tail -n +2 | awk '{print $9 $10 $11}' | tr '\n' ' ')"

sinks=(--sink "hidraw:$links/hid-gamepad?report=gamepad" --sink "hidraw:$links/hid-mouse?report=mouse"
       --sink "hidraw:$links/hid-pose?report=pose")
# Unprivileged without the group: refused, naming the node.
set +e
setpriv --reuid=65534 --regid=65534 --clear-groups --inh-caps=-all --bounding-set=-all \
  "$daemon" --db "$db" --source sim:rigid "${sinks[@]}" > nogroup.log 2>&1; rc=$?
set -e
[ $rc -ne 0 ] && grep -q "hid: open $links/hid-gamepad.*ermission denied" nogroup.log ||
  { cat nogroup.log; vm_fail "without the group: rc=$rc"; }
vm_log "as nobody without group $group: refused: $(grep 'hid: open' nogroup.log | head -1)"

# Unprivileged in the group, no capabilities at all, no new privileges.
setpriv --reuid=65534 --regid=$gid --clear-groups --inh-caps=-all --bounding-set=-all --no-new-privs \
  "$daemon" --db "$db" --source sim:rigid --pace 30 "${sinks[@]}" > daemon.log 2>&1 &
pid=$!
"$host" --count 20 --idle-ms 60000 -o host.jsonl 2> host.err || { cat host.err daemon.log; vm_fail "host client read"; }
found=$(grep -c '"found":true' host.jsonl || true)
[ "$found" -ge 10 ] || { head -3 host.jsonl; cat daemon.log; vm_fail "only $found of 20 host-read poses found the glove"; }
vm_log "host read 20 pose reports from the unprivileged daemon, $found with the glove"
[ "$(awk '/^CapEff/ {print $2}' /proc/$pid/status)" = 0000000000000000 ] || vm_fail "daemon has capabilities"

"$host" --idle-ms 3000 -o tail.jsonl 2> /dev/null &
reader=$!
sleep 1
kill -TERM $pid
wait $pid || { cat daemon.log; vm_fail "chromocapd exited non-zero on SIGTERM"; }
wait $reader || true
last=$(tail -1 tail.jsonl)
echo "$last" | grep -q '"found":false' || { cat daemon.log; vm_fail "last report after SIGTERM is not neutral: $last"; }
vm_log "SIGTERM: exit 0, last report neutral"

"$gadget" down --links "$links" || vm_fail "chromocap-gadget down"
[ ! -e /sys/kernel/config/usb_gadget/chromocap ] || vm_fail "gadget still in configfs"
[ ! -e "$links/hid-gamepad" ] || vm_fail "links left behind"
vm_log "split_service: PASS"
