# firmware: chromocapd, the appliance program (camera -> tracker -> HID / CAN / uinput / JSON).
add_library(chromocap_appliance STATIC appliance_config.cpp)
target_include_directories(chromocap_appliance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_appliance PUBLIC chromocap::core PRIVATE chromocap::warnings)

if(TARGET chromocap::session)
  add_executable(chromocapd main.cpp)
  target_link_libraries(chromocapd PRIVATE chromocap_appliance chromocap::session chromocap::platform
    CLI11::CLI11 chromocap::warnings)
endif()
