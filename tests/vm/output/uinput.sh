#!/bin/bash
# VM: the uinput sink's virtual gamepad and mouse appear on evdev with the right axes, and
# published poses arrive as the mapped values. Args: <output_vm_probe>
source "$CHROMOCAP_VM_LIB/guest.sh"
vm_modprobe uinput
vm_modprobe evdev
vm_wait_for /dev/uinput
"$1" uinput || vm_fail "uinput probe"
vm_log "uinput: PASS"
