// The body's CAN message set (docs/BODY.md; firmware/chromocap.dbc, CHROMOCAP_BODY_*): six
// classic 8-byte frames per frame pair at base + kBodyBlock + offset (0x320..0x325 for the
// default base 0x300, after the two hands' 0x300..0x319). Little-endian ("Intel") signals.
//   +0 BodyStatus      bit 0 Found | 16..23 AliveCounter u8 | 24..31 Dropped u8 | 32..63 Frame u32
//   +1 BodyPelvis      0..15 PelvisX | 16..31 PelvisY | 32..47 PelvisZ (int16, 1 mm: the body
//                      stands metres away, beyond the hand's 0.1 mm range) | 48..55 AliveCounter
//   +2 BodyOrientation 0..13 RotX | 14..27 RotY | 28..41 RotZ (the pelvis rotation vector) |
//                      42..55 NeckTurn (int14, 1e-3 rad) | 56..63 AliveCounter
//   +3 BodyTorso       0..13 SpineFlex | 14..27 SpineLateral | 28..41 SpineTwist |
//                      42..55 NeckFlex (int14, 1e-3 rad) | 56..63 AliveCounter
//   +4 BodyRightArm, +5 BodyLeftArm
//                      0..13 ShoulderFlex | 14..27 ShoulderAbduction | 28..41 ShoulderTwist |
//                      42..55 ElbowFlex (int14, 1e-3 rad) | 56..63 AliveCounter
// The angles are body_model.h's DOFs (body_dof); a body not found sends Found = 0 and zeros.
#pragma once

#include "chromocap/platform/output/body_sink.h"
#include "chromocap/platform/output/can_messages.h"

#include <span>

namespace chromocap::platform::can {

inline constexpr std::uint32_t kBodyBlock = 0x20;
enum BodyOffset : std::uint32_t {
  kBodyStatus = 0,
  kBodyPelvis = 1,
  kBodyOrientation = 2,
  kBodyTorso = 3,
  kBodyFirstArm = 4,  // + a for arm a (0 right, 1 left), as body_dof::arm
};
inline constexpr int kBodyFrameCount = 6;
inline constexpr float kBodyLengthLsbMm = 1.0f;
inline constexpr float kBodyAngleLsbRad = 1e-3f;
// The highest base ID whose body block still fits the 11-bit ID space.
inline constexpr std::uint32_t kMaxBodyBaseId = kMaxStandardId - kBodyBlock - (kBodyFrameCount - 1u);

void packBody(const TrackedBody& body, const Counters& counters, std::uint32_t baseId,
              std::span<Frame, kBodyFrameCount> out);

}  // namespace chromocap::platform::can
