#!/bin/bash
# chromocap-arm64-feed.service (test only, before chromocapd): vivid's capture node shows what
# is written to its output node (Loop Video, as tests/vm/e2e does with e2e_vm_tool), and
# v4l2-ctl streams the glove frames into the output in a loop; candump logs vcan0. Writes its findings to /run/chromocap-arm64/ for check.sh.
set -euo pipefail
run=/run/chromocap-arm64
frames=/usr/local/share/chromocap-test/frames.rgb
mkdir -p "$run"
say() { echo "chromocap-arm64-feed: $*"; }
die() { say "FAIL: $*"; echo "$*" > "$run/feed.failed"; exit 1; }
# The device nodes get their groups (video for the camera) from udev's rules.
udevadm settle --timeout=120 || true
cap= out=
for i in $(seq 1 100); do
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
[ -n "$cap" ] && [ -n "$out" ] || die "vivid created no capture/output node pair"
# chromocapd.conf names /dev/video0 as the camera, as a board with one camera would.
[ "$cap" = /dev/video0 ] || die "vivid's capture node is $cap, the configuration reads /dev/video0"
say "vivid: capture $cap, output $out"
v4l2-ctl -d "$cap" --set-input=0 > /dev/null || die "select vivid's HDMI input"
v4l2-ctl -d "$cap" -c osd_text_mode=2 -c loop_video=1 || die "vivid's Loop Video / OSD Text Mode controls"
[ "$(v4l2-ctl -d "$cap" -C loop_video)" = "loop_video: 1" ] || die "Loop Video did not stick"
v4l2-ctl -d "$out" --set-output=0 --set-fmt-video-out=width=640,height=480,pixelformat=RGB3 > /dev/null ||
  die "set vivid's output to 640x480 RGB24"
[ -s "$frames" ] || die "no frames in $frames"

# v4l2-ctl streams the frames into the output at its 59.94 Hz, in a loop, each frame once (an
# output buffer is shown until the next comes); it prints one '>' per buffer it queued.
setsid v4l2-ctl -d "$out" --stream-out-mmap=3 --stream-loop --stream-from="$frames" \
  > "$run/writer.log" 2>&1 < /dev/null &
echo $! > "$run/writer.pid"
for i in $(seq 1 300); do
  grep -qs '>' "$run/writer.log" && break
  kill -0 "$(cat "$run/writer.pid")" 2> /dev/null || break
  sleep 0.1
done
grep -qs '>' "$run/writer.log" || die "the frame writer did not start: $(head -c 400 "$run/writer.log")"
say "frame writer running ($(($(stat -c %s "$frames") / 921600)) frames of 640x480 RGB24, looped)"

setsid candump -L vcan0 > "$run/can.log" 2> "$run/candump.err" < /dev/null &
echo $! > "$run/candump.pid"
for i in $(seq 1 200); do grep -qs vcan0 /proc/net/can/rcvlist_all && break; sleep 0.05; done
grep -qs vcan0 /proc/net/can/rcvlist_all || die "candump never bound to vcan0"
say "candump on vcan0"
