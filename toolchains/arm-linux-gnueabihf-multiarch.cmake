# The whole appliance cross-built for armhf Debian / Raspberry Pi OS (the deb-armhf preset): the
# arm-linux-gnueabihf cross toolchain (ARMv7-A + NEON, arm-linux-gnueabihf.cmake), plus Debian's
# multiarch armhf libraries (tools/install-deps.sh --arch armhf: `dpkg --add-architecture armhf`,
# then tools/debian-packages-cross.txt as libpng-dev:armhf ...) found under / in
# /usr/lib/arm-linux-gnueabihf, and their .pc files through the cross pkg-config wrapper
# (pkgconf:armhf).
include(${CMAKE_CURRENT_LIST_DIR}/arm-linux-gnueabihf.cmake)
list(APPEND CMAKE_FIND_ROOT_PATH /)
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabihf)
set(PKG_CONFIG_EXECUTABLE /usr/bin/arm-linux-gnueabihf-pkg-config CACHE FILEPATH "")
