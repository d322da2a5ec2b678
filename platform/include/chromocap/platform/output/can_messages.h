// The chromocap CAN message set, defined once; firmware/chromocap.dbc describes the same
// frames for the default base ID 0x300 (tests/platform/output/can_dbc_test checks the two
// agree). IDs are 11-bit standard IDs `base + offset`; all signals are little-endian (DBC
// "Intel", @1). Units as fixed_point.h: lengths 0.1 mm, angles 1e-4 rad (finger angles in
// classic frames 1e-3 rad, 14-bit), confidence in steps of 1/250.
//
// Two hands (issue 11): hand id 0 (the left glove; the only hand of a single-hand set-up) sends
// at base + offset as before; hand id 1 (the right glove) sends the same messages at
// base + kHandIdStride + offset. Status (and FdPose) bit 1 Hand says which, too.
//
// Classic CAN (fd=0): 8 frames of 8 bytes per pose, all carrying the same AliveCounter so a
// receiver can tell which frames belong to one pose.
//   +0 Status    bit 0 Found | bit 1 Hand (0 left, 1 right) | bits 8..15 Confidence u8 x0.004 | 16..23 AliveCounter u8
//                (+1 per pose the sender tried to send: gaps are drops) |
//                24..31 Dropped u8 (poses this sink failed to send, wraps) | 32..63 Frame u32
//   +1 Position  0..15 PosX | 16..31 PosY | 32..47 PosZ  (int16, 0.1 mm) | 48..55 AliveCounter
//   +2 Rotation  0..15 RotX | 16..31 RotY | 32..47 RotZ  (int16, 1e-4 rad, rotation vector) |
//                48..55 AliveCounter
//   +3..+7 Thumb, Index, Middle, Ring, Little:
//                0..13 BaseFlex | 14..27 BaseAbd | 28..41 MidFlex | 42..55 DistFlex
//                (int14, 1e-3 rad, +-8.191 rad) | 56..63 AliveCounter
// CAN FD (fd=1, when the interface's MTU allows it; classic otherwise):
//   +8 FdPose (64 bytes) bytes 0..3 as Status bytes 0..3 | 4..7 Frame u32 |
//                8..11 TimestampMs u32 (capture time, ms, wraps) | 12..17 PosX/Y/Z int16 0.1 mm |
//                18..23 RotX/Y/Z int16 1e-4 rad | 24..63 Finger angles [f*4+j] int16 1e-4 rad
//   +9 FdJoints (48 bytes) byte 0 AliveCounter | 1 reserved | 2..37 six joints x,y,z int16
//                0.1 mm: wrist, thumb tip, index tip, middle tip, ring tip, little tip |
//                38..47 reserved
// A lost glove is sent as Found = 0 with every pose signal zero (neutral, never stale).
#pragma once

#include "chromocap/tracked_pose.h"

#include <array>
#include <cstdint>
#include <span>

namespace chromocap::platform::can {

inline constexpr std::uint32_t kDefaultBaseId = 0x300;
inline constexpr std::uint32_t kMaxStandardId = 0x7FF;

enum Offset : std::uint32_t {
  kStatus = 0,
  kPosition = 1,
  kRotation = 2,
  kFirstFinger = 3,  // + f for finger f (0 thumb .. 4 little)
  kFdPose = 8,
  kFdJoints = 9,
  kOffsetCount = 10,
};

inline constexpr std::uint32_t kHandIdStride = 0x10;
// The IDs a two-hand sender uses: base .. base + kIdSpan - 1.
inline constexpr std::uint32_t kIdSpan = kHandIdStride + kOffsetCount;
// The first ID of a hand's messages.
constexpr std::uint32_t handBaseId(std::uint32_t base, HandSide hand) {
  return base + (hand == HandSide::kRight ? kHandIdStride : 0u);
}

inline constexpr int kClassicFramesPerPose = 8;
inline constexpr int kFdFramesPerPose = 2;
inline constexpr std::array<int, 6> kFdJointIds{0, 4, 8, 12, 16, 20};  // wrist + 5 tips

inline constexpr float kConfidenceLsb = 0.004f;
inline constexpr float kClassicFingerLsbRad = 1e-3f;

struct Frame {
  std::uint32_t id = 0;
  std::uint8_t length = 0;  // 8 for classic; 48 or 64 for FD
  bool fd = false;
  std::array<std::uint8_t, 64> data{};
};

// What the status fields carry besides the pose.
struct Counters {
  std::uint8_t alive = 0;    // increments once per pose sent
  std::uint8_t dropped = 0;  // poses not sent (wraps)
};

void packClassic(const TrackedPose& pose, const Counters& counters, std::uint32_t baseId,
                 std::span<Frame, kClassicFramesPerPose> out);
void packFd(const TrackedPose& pose, const Counters& counters, std::uint32_t baseId,
            std::span<Frame, kFdFramesPerPose> out);

// Little-endian ("Intel") bit field access, as DBC @1 signals: `start` is the LSB's bit
// number, counting bit 0 of byte 0 upward.
void putBits(std::span<std::uint8_t> data, int start, int length, std::uint64_t value);
std::uint64_t getBits(std::span<const std::uint8_t> data, int start, int length);

}  // namespace chromocap::platform::can
