// What the tracker publishes for each frame: the unit that HID, CAN, uinput, JSON lines and the
// host client all carry.
#pragma once

#include "chromocap/types.h"

#include <cstdint>

namespace chromocap {

struct TrackedPose {
  std::uint64_t frame = 0;         // frame sequence number from the source
  std::uint64_t timestampNs = 0;   // capture time of the frame (source clock)
  bool found = false;              // false: 'no glove' (pose fields are then neutral, not stale)
  float confidence = 0.0f;         // 0..1
  HandPose pose = HandPose::Zero();
  Joints3 joints3{};               // mm, camera frame
  Joints2 joints2{};               // px
};

}  // namespace chromocap
