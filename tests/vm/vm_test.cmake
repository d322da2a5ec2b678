# chromocap_add_vm_test(NAME name SCRIPT guest.sh [ARGS arg ...] [TIMEOUT seconds])
#
# Registers a CTest test (label `vm`) that boots the Debian 12 kernel under qemu through
# tests/vm/run-vm-test.sh and runs `guest.sh ARGS...` as root in a chroot of this machine's
# root filesystem. ARGS may use generator expressions, e.g. $<TARGET_FILE:my_vm_probe>, so
# the guest script receives the paths of the binaries it drives. The test fails (never
# skips) when the VM cannot run. Include this file from any CMakeLists.txt:
#   include(${PROJECT_SOURCE_DIR}/tests/vm/vm_test.cmake)
include_guard(GLOBAL)

set(CHROMOCAP_VM_RUNNER ${CMAKE_CURRENT_LIST_DIR}/run-vm-test.sh)

function(chromocap_add_vm_test)
  cmake_parse_arguments(V "" "NAME;SCRIPT;TIMEOUT" "ARGS" ${ARGN})
  if(NOT V_TIMEOUT)
    set(V_TIMEOUT 240)
  endif()
  math(EXPR ctest_timeout "${V_TIMEOUT} + 60")
  add_test(NAME ${V_NAME}
    COMMAND ${CHROMOCAP_VM_RUNNER} --timeout ${V_TIMEOUT} ${V_SCRIPT} ${V_ARGS})
  set_tests_properties(${V_NAME} PROPERTIES
    LABELS vm TIMEOUT ${ctest_timeout}
    ENVIRONMENT "CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};CHROMOCAP_BUILD_DIR=${CMAKE_BINARY_DIR}")
endfunction()
