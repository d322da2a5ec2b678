// Hand poses for the output tests: a plausible tracked pose with distinct values everywhere
// (so a swapped or shifted field shows), and gesture poses built from the DOF layout.
#pragma once

#include "chromocap/tracked_pose.h"

namespace chromocap::test {

inline TrackedPose samplePose(std::uint64_t frame = 1234567) {
  TrackedPose p;
  p.frame = frame;
  p.timestampNs = 5'000'123'456'789ull;
  p.found = true;
  p.confidence = 0.8125f;
  p.pose[0] = 12.3f;
  p.pose[1] = -45.6f;
  p.pose[2] = 512.7f;
  p.pose[3] = 3.0f;
  p.pose[4] = -0.25f;
  p.pose[5] = 0.125f;
  for (int i = 6; i < kDofCount; ++i) p.pose[i] = 0.05f * static_cast<float>(i - 14);
  for (int j = 0; j < kJointCount; ++j) {
    const float f = static_cast<float>(j);
    p.joints3[j] = Vec3f(10.0f + f, -20.0f - 2.0f * f, 500.0f + 3.5f * f);
    p.joints2[j] = Vec2f(320.5f + f, 240.25f - f);
  }
  return p;
}

// An open hand at `wrist`, fingers straight, tips apart; joints laid out in a plane.
inline TrackedPose openHand(Vec3f wrist = Vec3f(0, 0, 500)) {
  TrackedPose p;
  p.found = true;
  p.confidence = 1.0f;
  p.pose.head<3>() = wrist;
  p.pose.segment<3>(3) = Vec3f(3.14159265f, 0, 0);  // the mapping's rest orientation
  for (int f = 0; f < kFingerCount; ++f) {
    for (int k = 0; k < 4; ++k) {
      p.joints3[1 + 4 * f + k] = wrist + Vec3f(-60.0f + 30.0f * f, -30.0f - 25.0f * k, 0);
    }
  }
  p.joints3[0] = wrist;
  return p;
}

inline void curl(TrackedPose& p, int finger, float perJointRad) {
  p.pose[dof::finger(finger, 0)] = perJointRad;
  p.pose[dof::finger(finger, 2)] = perJointRad;
  p.pose[dof::finger(finger, 3)] = perJointRad;
}

}  // namespace chromocap::test
