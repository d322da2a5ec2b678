# 64-bit ARM boards (Raspberry Pi 3/4/5, Zero 2 W, RK3566/RK3588): Debian's g++-aarch64-linux-gnu.
# Advanced SIMD (NEON) is part of the base ARMv8-A ISA; -mcpu targets the Cortex-A53/A72 class.
set(CHROMOCAP_TRIPLE aarch64-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CHROMOCAP_QEMU qemu-aarch64-static)
set(CMAKE_CXX_FLAGS_INIT "-march=armv8-a")
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-common.cmake)
