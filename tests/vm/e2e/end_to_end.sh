#!/bin/bash
# VM, end to end (issue 4): simulated glove frames are written to vivid's HDMI video output
# and looped back to its HDMI capture (the Loop Video control); chromocapd tracks the capture
# node and publishes every pose to SocketCAN (vcan0), the USB HID gadget (dummy_hcd +
# libcomposite) and a JSON-lines file — the tracker's own output, the reference. Then:
#   - the capture delivers the written frames pixel for pixel (before chromocapd starts);
#   - the tracking is real: the glove found in most frames, each wrist near a true wrist;
#   - candump's frames, decoded with firmware/chromocap.dbc by python3-canmatrix, carry every
#     pose's values within the DBC's quantisation, one message set per pose, in order;
#   - the kernel's HID parser accepted the gadget: hid-generic bound its three interfaces
#     (hidraw nodes), and an evdev gamepad with the expected axes and buttons appeared whose
#     every report is the gamepad mapping of a tracked pose, in order;
#   - chromocap-host (libusb) read vendor reports equal to the tracker's poses of the same
#     frame numbers after the report's fixed-point quantisation.
# It also prints chromocapd's --stats lines (fps, drops, capture-to-report latency) as
# "vivid latency:" lines (docs/RESULTS.md "Latency": under TCG they measure the emulator).
# Args: <e2e_vm_tool> <chromocapd> <chromocap-host> <assets dir from prepare_assets.sh>
source "$CHROMOCAP_VM_LIB/guest.sh"
tool=$1 daemon=$2 host=$3 assets=$4
frames=${CHROMOCAP_E2E_FRAMES:-70}
reads=$((frames * 3 / 7))  # vendor reports the host client reads, then exits (it starts late)
dbc=$CHROMOCAP_SOURCE_DIR/firmware/chromocap.dbc
decode=$CHROMOCAP_SOURCE_DIR/tests/vm/output/decode_can.py
for f in "$tool" "$daemon" "$host"; do [ -x "$f" ] || vm_fail "missing binary $f"; done
for f in e2e.chromodb colours.txt frames/truth.jsonl; do
  [ -f "$assets/$f" ] || vm_fail "missing $assets/$f (the vm_end_to_end_assets fixture makes it)"
done
command -v candump > /dev/null || vm_fail "candump missing (apt-get install can-utils)"
/usr/bin/python3 -c "import canmatrix" || vm_fail "python3-canmatrix missing"

# vivid: one HDMI input on the capture node, one HDMI output on the output node; both default
# to 640x480p59.94 DV timings, and both sides are set to 640x480 RGB24 progressive, as the
# loop requires (vivid.rst, "Video, Sliced VBI and HDMI CEC Looping").
vm_modprobe vivid n_devs=1 node_types=0x101 num_inputs=1 input_types=0x3 num_outputs=1 output_types=0x1
cap= out=
for i in $(seq 1 50); do
  for d in /sys/class/video4linux/video*; do
    [ -e "$d/name" ] || continue
    case $(cat "$d/name") in
      *vid-cap) cap=/dev/$(basename "$d");;
      *vid-out) out=/dev/$(basename "$d");;
    esac
  done
  [ -n "$cap" ] && [ -n "$out" ] && [ -e "$cap" ] && [ -e "$out" ] && break
  sleep 0.1
done
[ -n "$cap" ] && [ -n "$out" ] || vm_fail "vivid created no capture/output node pair"
vm_log "vivid: capture $cap, output $out"

"$tool" loop "$cap" 0 || vm_fail "vivid loop controls"
"$tool" play "$out" "$assets/frames" 100 play.ready > play.log 2>&1 &
play=$!
for i in $(seq 1 300); do [ -e play.ready ] && break; kill -0 $play 2> /dev/null || break; sleep 0.1; done
[ -e play.ready ] || { cat play.log; vm_fail "the frame writer did not start"; }
cat play.log
# Loop off, the capture shows vivid's test pattern: proves the pixel comparison can fail.
"$tool" grab "$cap" "$assets/frames" 2 unlooped || vm_fail "written frames seen without the loop"
"$tool" loop "$cap" 1 || vm_fail "vivid loop controls"
"$tool" grab "$cap" "$assets/frames" 3 looped || vm_fail "the looped capture is not the written frames"

vm_modprobe vcan
vm_modprobe can-raw
ip link add dev vcan0 type vcan || vm_fail "ip link add vcan0"
ip link set vcan0 up || vm_fail "vcan0 up"
candump -L vcan0 > can.log &
dump=$!
for i in $(seq 1 200); do grep -qs vcan0 /proc/net/can/rcvlist_all && break; sleep 0.05; done
grep -qs vcan0 /proc/net/can/rcvlist_all || vm_fail "candump never bound to vcan0"

for m in dummy_hcd libcomposite usb_f_hid usbhid hid_generic evdev; do vm_modprobe $m; done
mountpoint -q /sys/kernel/config || mount -t configfs configfs /sys/kernel/config || vm_fail "mount configfs"

"$daemon" --db "$assets/e2e.chromodb" --colours "$assets/colours.txt" --source "v4l2:$cap?format=rgb24" \
  --sink can:vcan0 --sink hid: --sink json:tracker.jsonl --frames "$frames" \
  --stats-every "${CHROMOCAP_E2E_STATS_EVERY:-2}" > daemon.log 2>&1 &
daemon_pid=$!
# hid-generic binds the gadget's gamepad, mouse and pose interfaces (a hidraw node each)
# once chromocapd has created the gadget.
for i in $(seq 1 600); do
  [ "$(ls /sys/bus/hid/drivers/hid-generic 2> /dev/null | grep -c ':1209:0001\.')" -ge 3 ] && break
  kill -0 $daemon_pid 2> /dev/null || break
  sleep 0.05
done
bound=$(ls /sys/bus/hid/drivers/hid-generic 2> /dev/null | grep -c ':1209:0001\.' || true)
hidraws=$(ls /dev/hidraw* 2> /dev/null | wc -l)
[ "$bound" -ge 3 ] && [ "$hidraws" -ge 3 ] ||
  { cat daemon.log; vm_fail "HID parser: hid-generic bound $bound interfaces, $hidraws hidraw nodes"; }
vm_log "hid-generic bound the gadget's $bound interfaces: $(echo /dev/hidraw*)"
"$host" --count $reads --idle-ms 30000 -o host.jsonl 2> host.err &
client=$!
# The client probes each HID interface by claiming it, which unbinds and rebinds usbhid there
# (the gamepad's evdev node is re-created); start the evdev recorder once it holds its own.
for i in $(seq 1 600); do
  grep -qs "reading poses" host.err && break
  kill -0 $client 2> /dev/null || break
  sleep 0.05
done
grep -qs "reading poses" host.err || { cat host.err; vm_fail "chromocap-host did not find the gadget"; }
"$tool" record-gamepad chromocap evdev.log > evdev.out 2>&1 &
recorder=$!

set +e
wait $daemon_pid; drc=$?
wait $client; hrc=$?
wait $recorder; rrc=$?
set -e
kill -0 $play 2> /dev/null || { cat play.log; vm_fail "the frame writer died while chromocapd ran"; }
kill $play
kill -TERM $dump; wait $dump 2> /dev/null || true  # candump flushes its log on SIGTERM
cat daemon.log evdev.out host.err
[ $drc -eq 0 ] || vm_fail "chromocapd exited with $drc"
# The latency read-out (issue 10 point 4; measured, not asserted): chromocapd's --stats lines,
# capture timestamp of vivid's buffer (59.94 Hz HDMI timings) to the last sink's return.
grep '^chromocapd: stats:' daemon.log | sed 's/^chromocapd: stats:/vivid latency:/' || vm_log "no --stats line (chromocapd ran under 2 s)"
[ $rrc -eq 0 ] || vm_fail "the evdev recorder failed ($rrc)"
[ $hrc -eq 0 ] || vm_fail "chromocap-host exited with $hrc before reading $reads reports"
# chromocapd sends every sink one neutral ('no glove') pose when it stops, after the tracked ones.
[ "$(wc -l < tracker.jsonl)" -eq $((frames + 1)) ] ||
  vm_fail "tracker.jsonl has $(wc -l < tracker.jsonl) poses, expected $frames tracked and the neutral one sent on stop"
tail -n 1 tracker.jsonl | grep -q '"found":false' || vm_fail "the last pose on stop is not neutral"
head -n "$frames" tracker.jsonl > tracked.jsonl

"$tool" check-track tracked.jsonl "$assets/frames/truth.jsonl" 0.8 20 || vm_fail "not a real tracking result"
# The neutral pose on stop reaches the bus unless the CAN sink drops it (a full socket buffer
# drops by design rather than block): the log holds the 70 tracked poses, with or without it.
/usr/bin/python3 "$decode" "$dbc" can.log tracker.jsonl 0 ||
  /usr/bin/python3 "$decode" "$dbc" can.log tracked.jsonl 0 || vm_fail "CAN frames do not decode to the tracked poses"
"$tool" check-evdev tracker.jsonl evdev.log $((frames / 7)) || vm_fail "evdev gamepad differs from the tracker"
"$tool" check-host tracked.jsonl host.jsonl host.err $reads || vm_fail "host-read vendor reports differ from the tracker"
vm_log "end to end: PASS"
