#!/bin/bash
# VM: SocketCAN sink on vcan0 (classic, then CAN FD), received by candump, decoded with the
# DBC by python3-canmatrix; then a downed vcan0 is counted and sending resumes.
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

for fd in 0 1; do
  candump -L vcan0 > "can$fd.log" &
  dump=$!
  sleep 0.5
  "$probe" can-send vcan0 40 $fd "expected$fd.jsonl" || vm_fail "can-send fd=$fd"
  sleep 0.5
  kill $dump; wait $dump 2>/dev/null || true
done
/usr/bin/python3 "$here/decode_can.py" "$dbc" can0.log expected0.jsonl 0 can1.log expected1.jsonl 1 \
  || vm_fail "DBC decode"

"$probe" can-down vcan0 || vm_fail "can-down"
vm_log "can: PASS"
