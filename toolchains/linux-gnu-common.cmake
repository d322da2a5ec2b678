# Shared part of the Debian cross toolchains. The including file sets CHROMOCAP_TRIPLE,
# CMAKE_SYSTEM_PROCESSOR and CHROMOCAP_QEMU before including this file.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${CHROMOCAP_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${CHROMOCAP_TRIPLE}-g++)
set(CMAKE_FIND_ROOT_PATH /usr/${CHROMOCAP_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# binfmt_misc is not available on the build machines: tests run through the emulator explicitly.
set(CMAKE_CROSSCOMPILING_EMULATOR ${CHROMOCAP_QEMU} -L /usr/${CHROMOCAP_TRIPLE})
