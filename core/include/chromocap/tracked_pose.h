// What the tracker publishes for each frame: the unit that HID, CAN, uinput, JSON lines and the
// host client all carry.
#pragma once

#include "chromocap/types.h"

#include <cstdint>

namespace chromocap {

// Where the glove is in the frame: the square crop the tracker looked the glove up with, in
// pixels (top-left corner and side), so an application can draw it. All zero when not found.
struct GloveBox {
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
  friend bool operator==(const GloveBox&, const GloveBox&) = default;
};

// A frame without the glove (found = false) is neutral in every field: zero pose, zero joints,
// zero box, zero confidence (the hand id stays: it says which hand was not found). Sinks rely on that instead of testing `found` everywhere.
struct TrackedPose {
  std::uint64_t frame = 0;         // frame sequence number from the source
  std::uint64_t timestampNs = 0;   // capture time of the frame (source clock)
  HandSide hand = HandSide::kLeft; // which hand (the tracker's model side; kept when not found)
  bool found = false;              // false: 'no glove' (pose fields are then neutral, not stale)
  float confidence = 0.0f;         // 0..1
  HandPose pose = HandPose::Zero();
  Joints3 joints3 = zeroJoints<Joints3>();  // mm, camera frame
  Joints2 joints2 = zeroJoints<Joints2>();  // px
  GloveBox box;
};

}  // namespace chromocap
