# firmware: chromocapd, the appliance program (camera -> tracker -> HID / CAN / uinput / JSON).
add_library(chromocap_appliance STATIC appliance_config.cpp)
target_include_directories(chromocap_appliance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_appliance PUBLIC chromocap::core PRIVATE chromocap::warnings)

if(TARGET chromocap::session)
  # The service: two-thread pipeline, recording, sd_notify, reload (appliance.h).
  add_library(chromocap_daemon STATIC
    appliance.cpp
    frame_exchange.cpp
    paced_source.cpp
    pipeline_stats.cpp
    rotating_recorder.cpp
    service_notifier.cpp
    tracking_pipeline.cpp)
  target_include_directories(chromocap_daemon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(chromocap_daemon PUBLIC chromocap_appliance chromocap::session chromocap::platform
    Threads::Threads PRIVATE chromocap::warnings)

  add_executable(chromocapd main.cpp)
  target_link_libraries(chromocapd PRIVATE chromocap_daemon chromocap::video CLI11::CLI11 chromocap::warnings)

  # The root-only half: the USB gadget set-up, run once by chromocap-setup.service.
  add_executable(chromocap-gadget gadget_main.cpp)
  target_link_libraries(chromocap-gadget PRIVATE chromocap::platform CLI11::CLI11 chromocap::warnings)
endif()
