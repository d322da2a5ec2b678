# 32-bit ARM boards running armhf Debian/Raspberry Pi OS (ARMv7-A with NEON): Debian's
# g++-arm-linux-gnueabihf. NEON must be asked for explicitly on ARMv7.
set(CHROMOCAP_TRIPLE arm-linux-gnueabihf)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(CHROMOCAP_QEMU qemu-arm-static)
set(CMAKE_CXX_FLAGS_INIT "-march=armv7-a -mfpu=neon-vfpv4 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/linux-gnu-common.cmake)
