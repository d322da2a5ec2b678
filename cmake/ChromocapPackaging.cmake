# install() rules and CPack .deb packages (issue 10 point 1). `cmake --preset deb-amd64` (or
# deb-arm64, deb-armhf) then `cmake --build --preset deb-amd64 --target package` writes, in the
# build tree:
#   chromocap        the appliance: chromocapd, chromocap-gadget + chromocap-setup (root set-up),
#                    systemd units, udev rule, /etc/chromocap and /etc/default config, DBC,
#                    postinst creating the service user
#   chromocap-tools  the chromocap command (database builder, simulator, evaluation)
#   chromocap-host   chromocap-host, the desktop client of the vendor pose report, + udev rule
#   chromocap-data   garments (Architecture: all)
#   chromocap-posedb the prebuilt pose database (Architecture: all; built by the
#                    `posedb` target, docs/DEPLOY.md says why it is prebuilt)
# Paths follow Debian 12: units in /lib/systemd/system, rules in /lib/udev/rules.d.
include(GNUInstallDirs)

set(CHROMOCAP_SHARE ${CMAKE_INSTALL_DATADIR}/chromocap)
set(CHROMOCAP_LIBEXEC ${CMAKE_INSTALL_LIBEXECDIR}/chromocap)
set(_deploy ${PROJECT_SOURCE_DIR}/deploy)

# chromocap (the appliance)
if(TARGET chromocapd)
  install(TARGETS chromocapd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT appliance)
  install(TARGETS chromocap-gadget RUNTIME DESTINATION ${CHROMOCAP_LIBEXEC} COMPONENT appliance)
  install(PROGRAMS ${_deploy}/libexec/chromocap-setup DESTINATION ${CHROMOCAP_LIBEXEC} COMPONENT appliance)
  install(FILES ${_deploy}/systemd/chromocapd.service ${_deploy}/systemd/chromocap-setup.service
          DESTINATION /lib/systemd/system COMPONENT appliance)
  install(FILES ${_deploy}/udev/71-chromocap-appliance.rules DESTINATION /lib/udev/rules.d COMPONENT appliance)
  install(FILES ${_deploy}/chromocapd.conf DESTINATION /etc/chromocap COMPONENT appliance)
  install(FILES ${_deploy}/default/chromocap DESTINATION /etc/default COMPONENT appliance)
  install(FILES ${PROJECT_SOURCE_DIR}/firmware/chromocap.dbc DESTINATION ${CHROMOCAP_SHARE} COMPONENT appliance)
  install(FILES ${PROJECT_SOURCE_DIR}/docs/DEPLOY.md DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/chromocap
          COMPONENT appliance)
endif()
if(TARGET chromocap)
  install(TARGETS chromocap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
endif()
if(TARGET chromocap-host)
  install(TARGETS chromocap-host RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT host)
  install(FILES ${_deploy}/udev/70-chromocap.rules DESTINATION /lib/udev/rules.d COMPONENT host)
endif()
install(DIRECTORY ${_deploy}/garments DESTINATION ${CHROMOCAP_SHARE} COMPONENT data)

# The pose database, built here once by the chromocap command (deterministic: the same options
# give the same bytes on every architecture) and shipped as its own package.
set(CHROMOCAP_POSEDB_ENTRIES 20000 CACHE STRING "Entries of the packaged pose database")
set(CHROMOCAP_POSEDB_FILE "" CACHE FILEPATH
    "A prebuilt database to package instead of building one (e.g. from the amd64 build for arm64)")
set(_posedb ${CMAKE_BINARY_DIR}/posedb/hand-20k.chromodb)
if(CHROMOCAP_POSEDB_FILE)
  set(_posedb ${CHROMOCAP_POSEDB_FILE})
  add_custom_target(posedb)
elseif(TARGET chromocap AND NOT CMAKE_CROSSCOMPILING)
  add_custom_command(OUTPUT ${_posedb}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/posedb
    COMMAND ${CMAKE_COMMAND} -E env CHROMOCAP_DATA_DIR=${_deploy}
            $<TARGET_FILE:chromocap> db build -q -n ${CHROMOCAP_POSEDB_ENTRIES} --seed 1 -o ${_posedb}
    DEPENDS chromocap COMMENT "Building the ${CHROMOCAP_POSEDB_ENTRIES}-entry pose database for chromocap-posedb")
  add_custom_target(posedb DEPENDS ${_posedb})
endif()
if(TARGET posedb)
  install(FILES ${_posedb} DESTINATION ${CHROMOCAP_SHARE}/posedb RENAME hand-20k.chromodb
          COMPONENT posedb OPTIONAL)
endif()

# Every package carries its copyright file and changelog (Debian policy 12.5, 12.7).
set(_docgen ${CMAKE_BINARY_DIR}/debian-doc)
file(MAKE_DIRECTORY ${_docgen})
execute_process(COMMAND gzip -9nc ${_deploy}/debian/changelog OUTPUT_FILE ${_docgen}/changelog.Debian.gz)
foreach(pkg chromocap chromocap-tools chromocap-host chromocap-data chromocap-posedb)
  if(pkg STREQUAL "chromocap")
    set(comp appliance)
  else()
    string(REPLACE "chromocap-" "" comp ${pkg})
  endif()
  install(FILES ${_deploy}/debian/copyright ${_docgen}/changelog.Debian.gz
          DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/${pkg} COMPONENT ${comp})
endforeach()

# CPack: one .deb per component.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME chromocap)
set(CPACK_PACKAGE_VENDOR "chromocap")
set(CPACK_PACKAGE_CONTACT "chromocap maintainers <maintainers@chromocap.example.org>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL appliance tools host data posedb)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
set(CPACK_STRIP_FILES ON)
if(CMAKE_CROSSCOMPILING)
  # The target's objcopy/strip, and dpkg-shlibdeps told which architecture's libraries to read.
  set(CPACK_STRIP_FILES OFF)  # stripped at link time instead (deb-* presets: -s)
  if(CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
    set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
  else()
    set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE armhf)
  endif()
endif()
set(_ver "${PROJECT_VERSION}-1")

set(CPACK_DEBIAN_APPLIANCE_PACKAGE_NAME chromocap)
set(CPACK_DEBIAN_APPLIANCE_DESCRIPTION "colour-glove hand tracker appliance
chromocapd tracks a hand wearing a 20-patch colour glove in the frames of an
ordinary camera (after R. Y. Wang, Practical Color-Based Motion Capture, MIT
2011) and sends the pose as a USB HID gamepad, mouse and pose report, on CAN or
as JSON lines.
It runs as an unprivileged, sandboxed systemd service; chromocap-setup.service
prepares the USB gadget and the CAN link as root.")
set(CPACK_DEBIAN_APPLIANCE_PACKAGE_DEPENDS "chromocap-data (= ${_ver}), adduser, iproute2, kmod, init-system-helpers (>= 1.52)")
set(CPACK_DEBIAN_APPLIANCE_PACKAGE_RECOMMENDS "chromocap-posedb (= ${_ver})")
set(CPACK_DEBIAN_APPLIANCE_PACKAGE_CONTROL_EXTRA
    ${_deploy}/debian/postinst ${_deploy}/debian/prerm ${_deploy}/debian/postrm ${_deploy}/debian/conffiles)
set(CPACK_DEBIAN_APPLIANCE_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME chromocap-tools)
set(CPACK_DEBIAN_TOOLS_DESCRIPTION "colour-glove hand tracker - command-line tools
The chromocap command: builds and inspects pose databases, fits colour models,
simulates glove sequences, tracks files and cameras and evaluates the tracker.")
set(CPACK_DEBIAN_TOOLS_PACKAGE_DEPENDS "chromocap-data (= ${_ver})")

set(CPACK_DEBIAN_HOST_PACKAGE_NAME chromocap-host)
set(CPACK_DEBIAN_HOST_DESCRIPTION "colour-glove hand tracker - desktop host client
chromocap-host reads the full 26-DOF pose report of a chromocap appliance
attached over USB (libusb); the udev rule lets the seat user open it.")

set(CPACK_DEBIAN_DATA_PACKAGE_NAME chromocap-data)
set(CPACK_DEBIAN_DATA_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_DATA_DESCRIPTION "colour-glove hand tracker - garment files
The glove definitions (patch layout and colours) chromocap tracks.")

set(CPACK_DEBIAN_POSEDB_PACKAGE_NAME chromocap-posedb)
set(CPACK_DEBIAN_POSEDB_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_POSEDB_DESCRIPTION "colour-glove hand tracker - prebuilt pose database
The ${CHROMOCAP_POSEDB_ENTRIES}-entry database of rendered hand poses with 192-bit
codes that chromocapd looks frames up in. The file format is little-endian and
fixed-point, so one file serves every architecture.")

include(CPack)
