// Shared vocabulary of the chromocap core: sizes, pose layout and small vector types.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>

namespace chromocap {

inline constexpr int kDofCount = 26;     // §6.1.1: 6 global + 4 per finger
inline constexpr int kFingerCount = 5;   // thumb, index, middle, ring, little
inline constexpr int kJointCount = 21;   // wrist + 4 per finger (the standard output skeleton)
inline constexpr int kPatchCount = 20;   // §3.3: twenty patches ...
inline constexpr int kColourCount = 10;  // ... coloured by ten colours, each used twice

// Which hand a model, database or tracked pose is of (hand_model.h, Sides). The value is the
// hand id on every output (JSON "hand", the vendor HID report, the CAN messages): 0, the
// thesis' left glove, is what a single-hand set-up has always tracked and sent.
enum class HandSide : std::uint8_t { kLeft = 0, kRight = 1 };

// Id 0 is background in every id map. Colour ids are 1..kColourCount, patch ids 1..kPatchCount.
inline constexpr std::uint8_t kBackground = 0;

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Vec2d = Eigen::Vector2d;
using Vec3d = Eigen::Vector3d;
using Mat3f = Eigen::Matrix3f;
using Mat3d = Eigen::Matrix3d;

// A hand pose q, §6.1.1. Layout:
//   q[0..2]  wrist position in camera coordinates, millimetres (OpenCV camera frame:
//            x right, y down, z forward);
//   q[3..5]  rotation vector (axis * angle, radians) taking hand-frame vectors to camera frame;
//   q[6 + 4f + j] finger f (0 thumb .. 4 little), joint j, radians:
//            j = 0 base flexion   (thumb: CMC flexion)
//            j = 1 base abduction (thumb: CMC abduction)
//            j = 2 middle flexion (PIP; thumb: MCP)
//            j = 3 distal flexion (DIP; thumb: IP)
// The hand frame (a left hand, as the thesis' glove, Figure 3-7): origin at the wrist joint,
// +Y from the wrist toward the middle-finger MCP, +Z out of the back of the hand (dorsal),
// +X = Y x Z. Flexion is positive when the finger curls toward the palm.
using HandPose = Eigen::Matrix<float, kDofCount, 1>;

namespace dof {
inline constexpr int kTx = 0, kTy = 1, kTz = 2;
inline constexpr int kRx = 3, kRy = 4, kRz = 5;
inline constexpr int kFirstFinger = 6;
constexpr int finger(int f, int j) { return kFirstFinger + 4 * f + j; }
}  // namespace dof

// Joint order of the 21-joint skeleton: 0 wrist, then per finger f (0 thumb .. 4 little)
// 1 + 4f + {0 base (MCP; thumb CMC), 1 PIP (thumb MCP), 2 DIP (thumb IP), 3 tip}.
using Joints3 = std::array<Vec3f, kJointCount>;  // millimetres, camera frame
using Joints2 = std::array<Vec2f, kJointCount>;  // pixels

// Eigen's fixed-size vectors are not zeroed by default construction (nor by `Joints3 j{}`).
template <typename JointsT>
JointsT zeroJoints() {
  JointsT j;
  j.fill(JointsT::value_type::Zero());
  return j;
}

}  // namespace chromocap
