// The chromocap HID gadget's report descriptors and report structs, defined once.
//
// The gadget is a composite USB device with one HID function (interface) per role, so each
// host-side driver sees one application collection (hid-generic would otherwise merge a
// gamepad and a mouse into one odd input device):
//   interface 0  gamepad   report ID 1   GamepadReport      (no driver needed: Game Pad)
//   interface 1  mouse     report ID 2   MouseReport
//   interface 2  pose      report ID 3   VendorPoseReport   (usage page 0xFF00, full pose)
//   interface 3  keyboard  no report ID  KeyboardReport     (boot protocol; only if enabled)
// Every report but the boot keyboard's starts with its report-ID byte, as written to
// /dev/hidgN and as read from the host's /dev/hidrawN or interrupt endpoint.
//
// Vendor pose report size: the full pose (26 DOFs + 21 x 3 joint coordinates in int16, plus
// header) is 202 bytes. We send it as ONE report on a high-speed interrupt endpoint
// (wMaxPacketSize 202 <= 1024) rather than splitting it over 64-byte full-speed reports:
// one write is one whole frame, so a host can never see half of one pose and half of the
// next when reports are dropped. The cost: the pose interface needs a high-speed link (every
// supported board's device port and dummy_hcd are high-speed). Gamepad, mouse and keyboard
// reports are small and work at any speed.
//
// All multi-byte fields are little-endian (USB HID's byte order); the structs are packed and
// their sizes checked against the descriptors by tests/platform/output/hid_descriptor_test.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <span>

namespace chromocap::platform::hid {

static_assert(std::endian::native == std::endian::little,
              "HID reports are packed structs in USB (little-endian) byte order");

inline constexpr std::uint8_t kGamepadReportId = 1;
inline constexpr std::uint8_t kMouseReportId = 2;
inline constexpr std::uint8_t kPoseReportId = 3;
inline constexpr std::uint8_t kPoseLayoutVersion = 1;
inline constexpr std::uint8_t kHatCentred = 8;  // outside 0..7: the hat's null state

// clang-format off
// Game Pad (Generic Desktop 0x01 / 0x05). 16 bytes incl. report ID.
inline constexpr std::uint8_t kGamepadDescriptor[] = {
  0x05, 0x01,        // Usage Page (Generic Desktop)
  0x09, 0x05,        // Usage (Game Pad)
  0xA1, 0x01,        // Collection (Application)
  0x85, kGamepadReportId, //   Report ID (1)
  0x09, 0x30, 0x09, 0x31, 0x09, 0x32,  //   Usage (X) (Y) (Z)
  0x09, 0x33, 0x09, 0x34, 0x09, 0x35,  //   Usage (Rx) (Ry) (Rz)
  0x16, 0x01, 0x80,  //   Logical Minimum (-32767)
  0x26, 0xFF, 0x7F,  //   Logical Maximum (32767)
  0x75, 0x10,        //   Report Size (16)
  0x95, 0x06,        //   Report Count (6)
  0x81, 0x02,        //   Input (Data,Var,Abs)
  0x05, 0x09,        //   Usage Page (Button)
  0x19, 0x01,        //   Usage Minimum (Button 1)
  0x29, 0x10,        //   Usage Maximum (Button 16)
  0x15, 0x00,        //   Logical Minimum (0)
  0x25, 0x01,        //   Logical Maximum (1)
  0x75, 0x01,        //   Report Size (1)
  0x95, 0x10,        //   Report Count (16)
  0x81, 0x02,        //   Input (Data,Var,Abs)
  0x05, 0x01,        //   Usage Page (Generic Desktop)
  0x09, 0x39,        //   Usage (Hat switch)
  0x15, 0x00,        //   Logical Minimum (0)
  0x25, 0x07,        //   Logical Maximum (7)
  0x35, 0x00,        //   Physical Minimum (0)
  0x46, 0x3B, 0x01,  //   Physical Maximum (315)
  0x65, 0x14,        //   Unit (English Rotation: degrees)
  0x75, 0x04,        //   Report Size (4)
  0x95, 0x01,        //   Report Count (1)
  0x81, 0x42,        //   Input (Data,Var,Abs,Null State)
  0x65, 0x00,        //   Unit (None)
  0x45, 0x00,        //   Physical Maximum (0)
  0x81, 0x03,        //   Input (Const) 4 bits padding
  0xC0,              // End Collection
};

// Mouse (Generic Desktop 0x01 / 0x02): 3 buttons, relative X, Y, wheel. 5 bytes incl. ID.
inline constexpr std::uint8_t kMouseDescriptor[] = {
  0x05, 0x01,        // Usage Page (Generic Desktop)
  0x09, 0x02,        // Usage (Mouse)
  0xA1, 0x01,        // Collection (Application)
  0x85, kMouseReportId,   //   Report ID (2)
  0x09, 0x01,        //   Usage (Pointer)
  0xA1, 0x00,        //   Collection (Physical)
  0x05, 0x09,        //     Usage Page (Button)
  0x19, 0x01,        //     Usage Minimum (1)
  0x29, 0x03,        //     Usage Maximum (3)
  0x15, 0x00,        //     Logical Minimum (0)
  0x25, 0x01,        //     Logical Maximum (1)
  0x75, 0x01,        //     Report Size (1)
  0x95, 0x03,        //     Report Count (3)
  0x81, 0x02,        //     Input (Data,Var,Abs)
  0x75, 0x05,        //     Report Size (5)
  0x95, 0x01,        //     Report Count (1)
  0x81, 0x03,        //     Input (Const) padding
  0x05, 0x01,        //     Usage Page (Generic Desktop)
  0x09, 0x30, 0x09, 0x31, 0x09, 0x38,  //     Usage (X) (Y) (Wheel)
  0x15, 0x81,        //     Logical Minimum (-127)
  0x25, 0x7F,        //     Logical Maximum (127)
  0x75, 0x08,        //     Report Size (8)
  0x95, 0x03,        //     Report Count (3)
  0x81, 0x06,        //     Input (Data,Var,Rel)
  0xC0,              //   End Collection
  0xC0,              // End Collection
};

// Vendor pose (usage page 0xFF00). 202 bytes incl. ID; see VendorPoseReport for the fields.
inline constexpr std::uint8_t kPoseDescriptor[] = {
  0x06, 0x00, 0xFF,  // Usage Page (Vendor Defined 0xFF00)
  0x09, 0x01,        // Usage (0x01: chromocap pose)
  0xA1, 0x01,        // Collection (Application)
  0x85, kPoseReportId,    //   Report ID (3)
  0x09, 0x10,        //   Usage (0x10: header: version, flags, hand id)
  0x15, 0x00,        //   Logical Minimum (0)
  0x26, 0xFF, 0x00,  //   Logical Maximum (255)
  0x75, 0x08,        //   Report Size (8)
  0x95, 0x03,        //   Report Count (3)
  0x81, 0x02,        //   Input (Data,Var,Abs)
  0x09, 0x11,        //   Usage (0x11: sequence, frame, timestamp low, timestamp high)
  0x27, 0xFF, 0xFF, 0xFF, 0x7F,  // Logical Maximum (2^31-1; values are raw uint32)
  0x75, 0x20,        //   Report Size (32)
  0x95, 0x04,        //   Report Count (4)
  0x81, 0x02,        //   Input (Data,Var,Abs)
  0x09, 0x12,        //   Usage (0x12: confidence, reserved)
  0x27, 0xFF, 0xFF, 0x00, 0x00,  // Logical Maximum (65535)
  0x75, 0x10,        //   Report Size (16)
  0x95, 0x02,        //   Report Count (2)
  0x81, 0x02,        //   Input (Data,Var,Abs)
  0x09, 0x13,        //   Usage (0x13: 26 DOFs, then 21 joints x 3)
  0x16, 0x00, 0x80,  //   Logical Minimum (-32768)
  0x26, 0xFF, 0x7F,  //   Logical Maximum (32767)
  0x75, 0x10,        //   Report Size (16)
  0x95, 0x59,        //   Report Count (89 = 26 + 63)
  0x81, 0x02,        //   Input (Data,Var,Abs)
  0xC0,              // End Collection
};

// Boot keyboard (HID 1.11 Appendix B.1), no report ID; 8-byte input, 1-byte LED output.
inline constexpr std::uint8_t kKeyboardDescriptor[] = {
  0x05, 0x01, 0x09, 0x06, 0xA1, 0x01,  // Generic Desktop / Keyboard / Collection (Application)
  0x05, 0x07, 0x19, 0xE0, 0x29, 0xE7,  //   Usage Page (Keyboard) modifiers E0..E7
  0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x08, 0x81, 0x02,  // 8 x 1 bit Input (Var)
  0x95, 0x01, 0x75, 0x08, 0x81, 0x01,  //   reserved byte (Const)
  0x95, 0x05, 0x75, 0x01, 0x05, 0x08, 0x19, 0x01, 0x29, 0x05, 0x91, 0x02,  // 5 LEDs Output
  0x95, 0x01, 0x75, 0x03, 0x91, 0x01,  //   LED padding (Const)
  0x95, 0x06, 0x75, 0x08, 0x15, 0x00, 0x25, 0x65,
  0x05, 0x07, 0x19, 0x00, 0x29, 0x65, 0x81, 0x00,  // 6 key codes Input (Array)
  0xC0,
};
// clang-format on

#pragma pack(push, 1)
// byte 0 reportId=1 | 1..12 int16 x,y,z,rx,ry,rz (-32767..32767) | 13..14 uint16 buttons
// (bit n = button n+1) | 15 bits 0..3 hat (0 = N .. 7 = NW clockwise, 8 = centred), 4..7 zero
struct GamepadReport {
  std::uint8_t reportId = kGamepadReportId;
  std::int16_t axes[6] = {};
  std::uint16_t buttons = 0;
  std::uint8_t hat = kHatCentred;
};
static_assert(sizeof(GamepadReport) == 16);

// byte 0 reportId=2 | 1 bits 0..2 buttons left,right,middle | 2 int8 dx | 3 int8 dy | 4 wheel
struct MouseReport {
  std::uint8_t reportId = kMouseReportId;
  std::uint8_t buttons = 0;
  std::int8_t dx = 0;
  std::int8_t dy = 0;
  std::int8_t wheel = 0;
};
static_assert(sizeof(MouseReport) == 5);

// byte 0 modifiers | 1 reserved | 2..7 key codes (Keyboard page 0x07), 0 = none
struct KeyboardReport {
  std::uint8_t modifiers = 0;
  std::uint8_t reserved = 0;
  std::uint8_t keys[6] = {};
};
static_assert(sizeof(KeyboardReport) == 8);

// byte   0      reportId = 3
//        1      layout version (kPoseLayoutVersion)
//        2      flags: bit 0 found (glove tracked); when clear every pose field is zero
//        3      hand id: 0 the left glove (what a single-hand set-up sends, as when this
//               byte was reserved), 1 the right glove (two-hand tracking, issue 11)
//        4..7   uint32 sequence: counts reports sent by this gadget (gaps = dropped)
//        8..11  uint32 frame: low 32 bits of TrackedPose::frame
//       12..19  uint64 timestampNs (TrackedPose::timestampNs)
//       20..21  uint16 confidence, 0..65535 = 0..1
//       22..23  reserved, 0
//       24..75  int16 dofs[26]: q[0..2] in 0.1 mm, q[3..25] in 1e-4 rad (fixed_point.h)
//       76..201 int16 joints[21][3]: camera-frame joint positions in 0.1 mm
struct VendorPoseReport {
  std::uint8_t reportId = kPoseReportId;
  std::uint8_t version = kPoseLayoutVersion;
  std::uint8_t flags = 0;
  std::uint8_t hand = 0;
  std::uint32_t sequence = 0;
  std::uint32_t frame = 0;
  std::uint64_t timestampNs = 0;
  std::uint16_t confidence = 0;
  std::uint16_t reserved1 = 0;
  std::int16_t dofs[26] = {};
  std::int16_t joints[21][3] = {};
};
static_assert(sizeof(VendorPoseReport) == 202);
#pragma pack(pop)

inline constexpr std::uint8_t kPoseFlagFound = 0x01;

// One HID function of the gadget: its descriptor, the bytes per report (what f_hid calls
// report_length, incl. the ID byte), and the interface subclass/protocol (boot keyboard 1/1).
struct HidFunctionSpec {
  const char* name;  // configfs instance name: functions/hid.<name>
  std::span<const std::uint8_t> descriptor;
  std::uint16_t reportLength;
  std::uint8_t subclass;
  std::uint8_t protocol;
};

inline constexpr HidFunctionSpec kGamepadFunction{"gamepad", kGamepadDescriptor,
                                                  sizeof(GamepadReport), 0, 0};
inline constexpr HidFunctionSpec kMouseFunction{"mouse", kMouseDescriptor, sizeof(MouseReport),
                                                0, 0};
inline constexpr HidFunctionSpec kPoseFunction{"pose", kPoseDescriptor, sizeof(VendorPoseReport),
                                               0, 0};
inline constexpr HidFunctionSpec kKeyboardFunction{"keyboard", kKeyboardDescriptor,
                                                   sizeof(KeyboardReport), 1, 1};

}  // namespace chromocap::platform::hid
