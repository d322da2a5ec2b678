# tools/hostclient: chromocap-host, the libusb client that reads the gadget's vendor pose
# report on a desktop host. Built only with libusb-1.0 (CHROMOCAP_HAVE_LIBUSB).
if(CHROMOCAP_HAVE_LIBUSB)
  file(READ ${PROJECT_SOURCE_DIR}/deploy/udev/70-chromocap.rules CHROMOCAP_UDEV_RULE)
  configure_file(udev_rule.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/udev_rule.h @ONLY)
  add_executable(chromocap-host chromocap_host.cpp usb_pose_reader.cpp)
  target_include_directories(chromocap-host PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
                             ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(chromocap-host PRIVATE chromocap::platform PkgConfig::LIBUSB
                        CLI11::CLI11 chromocap::warnings)
endif()
