#!/bin/bash
# VM: SocketCAN sink on vcan0 (classic, then CAN FD), received by candump, decoded with the
# DBC by python3-canmatrix; then a downed vcan0 is counted and sending resumes; then a bus-off
# error frame (injected: vcan has no controller) is counted and reported, and a restart clears it.
# Args: <output_vm_probe>
source "$CHROMOCAP_VM_LIB/guest.sh"
probe=$1
dbc=$CHROMOCAP_SOURCE_DIR/firmware/chromocap.dbc
here=$CHROMOCAP_VM_SCRIPT_DIR
command -v candump >/dev/null || vm_fail "candump missing (apt-get install can-utils)"
/usr/bin/python3 -c "import canmatrix" || vm_fail "python3-canmatrix missing"
vm_modprobe vcan
vm_modprobe can-raw
ip link add dev vcan0 type vcan || vm_fail "ip link add vcan0"
ip link set vcan0 mtu 72 up || vm_fail "vcan0 up (FD MTU)"

count=40
for fd in 0 1; do
  candump -L vcan0 > "can$fd.log" &
  dump=$!
  # Bounded wait until candump's receive filter is registered on vcan0 (frames sent
  # before that would be missed, not lost by us).
  for i in $(seq 1 200); do
    grep -qs vcan0 /proc/net/can/rcvlist_all && break; sleep 0.05
  done
  grep -qs vcan0 /proc/net/can/rcvlist_all || vm_fail "candump never bound to vcan0"
  "$probe" can-send vcan0 $count $fd "expected$fd.jsonl" || vm_fail "can-send fd=$fd"
  sleep 1
  kill -TERM $dump; wait $dump 2>/dev/null || true  # candump flushes its log on SIGTERM
  vm_log "candump fd=$fd: $(wc -l < "can$fd.log") frames"
done
/usr/bin/python3 "$here/decode_can.py" "$dbc" can0.log expected0.jsonl 0 can1.log expected1.jsonl 1 \
  || vm_fail "DBC decode"

"$probe" can-down vcan0 || vm_fail "can-down"
"$probe" can-busoff vcan0 || vm_fail "can-busoff"
vm_log "can: PASS"
