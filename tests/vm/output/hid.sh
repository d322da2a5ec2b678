#!/bin/bash
# VM: the USB HID gadget on dummy_hcd. The kernel's HID parser must accept our descriptors
# (hid-generic binds, evdev shows the gamepad's axes and buttons and the mapped values), the
# libusb host client must read back the vendor reports equal to what was sent, a host that
# stops reading must not block the sender, and the client must report no device, no
# permission and a device that disappears.
# Args: <output_vm_probe> <chromocap-host>
source "$CHROMOCAP_VM_LIB/guest.sh"
probe=$1 host=$2
out=$CHROMOCAP_VM_OUT
for m in dummy_hcd libcomposite usb_f_hid usbhid hid_generic evdev; do vm_modprobe $m; done
# configfs is a module in Debian's kernel: it exists only now that libcomposite pulled it in.
mountpoint -q /sys/kernel/config || mount -t configfs configfs /sys/kernel/config \
  || vm_fail "mount configfs"

set +e
"$host" --idle-ms 500 > /dev/null 2> nodev.err; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "no chromocap device" nodev.err || vm_fail "no device: rc=$rc $(cat nodev.err)"
vm_log "host client without a device: exit 2, '$(head -1 nodev.err)'"

touch "$out/keep_gadget"
"$probe" hid "$out" > probe.log 2>&1 &
probe_pid=$!
for i in $(seq 1 300); do [ -e "$out/gadget_ready" ] && break; kill -0 $probe_pid 2>/dev/null || break; sleep 0.1; done
[ -e "$out/gadget_ready" ] || { cat probe.log; vm_fail "gadget not ready"; }
cat probe.log
ls /dev/hidraw* >/dev/null 2>&1 || vm_fail "no host-side hidraw: the HID parser rejected a descriptor"

set +e
setpriv --reuid=65534 --regid=65534 --clear-groups "$host" --idle-ms 500 > /dev/null 2> perm.err; rc=$?
set -e
[ $rc -eq 3 ] && grep -q 'ATTR{idVendor}=="1209"' perm.err || vm_fail "no permission: rc=$rc $(cat perm.err)"
vm_log "host client as nobody: exit 3 with the udev rule"

"$host" --count 25 --idle-ms 5000 -o host.jsonl 2> host.err || { cat host.err; vm_fail "host client read"; }
cat host.err
touch "$out/host_done"
for i in $(seq 1 300); do [ -e "$out/gadget_serving" ] && break; kill -0 $probe_pid 2>/dev/null || break; sleep 0.1; done
[ -e "$out/gadget_serving" ] || { cat probe.log; vm_fail "sender blocked or failed after the host stopped reading"; }
"$probe" hid-check host.jsonl "$out/expected.jsonl" 25 || vm_fail "host-read poses differ"

"$host" --idle-ms 5000 -o /dev/null 2> gone.err &
client=$!
sleep 1
rm "$out/keep_gadget"
set +e
wait $client; rc=$?
wait $probe_pid; prc=$?
set -e
cat probe.log
[ $prc -eq 0 ] || vm_fail "probe failed"
[ $rc -eq 4 ] && grep -q "disconnected" gone.err || vm_fail "device gone: rc=$rc $(cat gone.err)"
vm_log "host client when the gadget disappears: exit 4, '$(tail -1 gone.err)'"
vm_log "hid: PASS"
