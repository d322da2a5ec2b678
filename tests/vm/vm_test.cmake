# chromocap_add_vm_test(NAME name SCRIPT guest.sh [ARGS arg ...] [TIMEOUT seconds]
#                       [VM_ARGS run-vm-test options, e.g. --with-vimc or --mem 1536])
#
# Registers a CTest test (label `vm`) that boots the Debian 12 kernel under qemu through
# tests/vm/run-vm-test.sh and runs `guest.sh ARGS...` as root in a chroot of this machine's
# root filesystem. ARGS may use generator expressions, e.g. $<TARGET_FILE:my_vm_probe>, so
# the guest script receives the paths of the binaries it drives. The test fails (never
# skips) when the VM cannot run. Include this file from any CMakeLists.txt:
#   include(${PROJECT_SOURCE_DIR}/tests/vm/vm_test.cmake)
include_guard(GLOBAL)

function(chromocap_add_vm_test)
  cmake_parse_arguments(V "" "NAME;SCRIPT;TIMEOUT" "ARGS;VM_ARGS" ${ARGN})
  if(NOT V_TIMEOUT)
    set(V_TIMEOUT 240)
  endif()
  math(EXPR ctest_timeout "${V_TIMEOUT} + 60")
  add_test(NAME ${V_NAME}
    COMMAND "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run-vm-test.sh" --timeout ${V_TIMEOUT} ${V_VM_ARGS} "${V_SCRIPT}" ${V_ARGS})
  set_tests_properties(${V_NAME} PROPERTIES
    LABELS vm TIMEOUT ${ctest_timeout}
    ENVIRONMENT "CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};CHROMOCAP_BUILD_DIR=${CMAKE_BINARY_DIR}")
endfunction()
