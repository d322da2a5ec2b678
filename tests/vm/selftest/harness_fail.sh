# Harness self-test: a failing guest script must fail the test (registered WILL_FAIL).
. "$CHROMOCAP_VM_LIB/guest.sh"
vm_fail "deliberate failure"
