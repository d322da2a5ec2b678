// USB identity of the chromocap HID gadget, in one place for the gadget (platform/output),
// the host client (tools/hostclient) and the udev rule (deploy/udev/70-chromocap.rules).
//
// 0x1209 is pid.codes' open-source VID; PID 0x0001 is one of its documented *test* PIDs
// (0x0000..0x0FFF are reserved for testing and private use). A product that ships must
// register its own PID; until then these are test IDs and must not be relied on elsewhere.
#pragma once

#include <cstdint>

namespace chromocap::platform::usb {

inline constexpr std::uint16_t kVendorId = 0x1209;
inline constexpr std::uint16_t kProductId = 0x0001;
inline constexpr std::uint16_t kDeviceBcd = 0x0100;   // bcdDevice 1.00
inline constexpr const char* kManufacturer = "chromocap";
inline constexpr const char* kProduct = "chromocap glove";

}  // namespace chromocap::platform::usb
