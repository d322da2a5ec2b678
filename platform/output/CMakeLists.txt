# platform/output: pose sinks (USB HID gadget, SocketCAN, uinput, JSON lines) and the pure
# wire formats they share with the host client and the tests.
target_sources(chromocap_platform PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/body_can.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/body_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/body_sink_factory.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/can_messages.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hid_gadget_sink.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hid_report_sink.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/input_mapping.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/json_lines_sink.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose_report_codec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose_sink_factory.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sink_uri.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_sink.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/uinput_sink.cpp)
if(CHROMOCAP_HAVE_LIBUSBGX)
  target_sources(chromocap_platform PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hid_gadget_usbgx.cpp)
  target_link_libraries(chromocap_platform PRIVATE PkgConfig::LIBUSBGX)
else()
  target_sources(chromocap_platform PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hid_gadget_unavailable.cpp)
endif()
