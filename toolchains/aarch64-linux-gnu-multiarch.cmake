# The whole appliance cross-built for arm64 Debian (the deb-arm64 preset): the aarch64 cross
# toolchain, plus Debian's multiarch arm64 libraries (`dpkg --add-architecture arm64`, then
# apt-get install libpng-dev:arm64 ... — docs/DEPLOY.md lists them) found under / in
# /usr/lib/aarch64-linux-gnu, and their .pc files through Debian's cross pkg-config wrapper.
include(${CMAKE_CURRENT_LIST_DIR}/aarch64-linux-gnu.cmake)
list(APPEND CMAKE_FIND_ROOT_PATH /)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(PKG_CONFIG_EXECUTABLE /usr/bin/aarch64-linux-gnu-pkg-config CACHE FILEPATH "")
