// Control-point generation for the test sequences (sequence.h). Private to tools/poses.
#pragma once

#include "sequence.h"

#include <cstdint>
#include <vector>

namespace chromocap::poses::detail {

// The hand-frame point whose camera-frame position the spline carries (mm).
Vec3f handCentre();

// A small deterministic generator (xoshiro256** seeded by splitmix64), so the sequences do
// not depend on the standard library's distributions.
class Random {
 public:
  explicit Random(std::uint64_t seed);
  double uniform();                         // [0, 1)
  float uniform(float lo, float hi);
  int below(int n);                         // 0 .. n-1

 private:
  std::uint64_t state_[4];
  std::uint64_t next();
};

struct SequenceStyle {
  double keyInterval = 1.0;  // seconds
  float positionStep = 100;  // mm per key, per axis (random walk)
  float yawStep = 30, pitchStep = 20, rollStep = 20;  // degrees per key (random walk)
  float yawMin = -30, yawMax = 30;        // about the camera y axis; 0 = palm toward the camera
  float pitchLimit = 25, rollLimit = 25;  // |pitch|, |roll| bounds; rollLimit < 0: unbounded
                                          // roll that drifts by up to rollStep per key
  bool drift = false;  // yaw keeps its direction between keys (bouncing off its limits)
};

// Fills `controls` (hand-centre poses) for `count` keys: global motion per `style` inside the
// workspace and the view, finger angles from `shapes` (one per key).
void makeControls(const std::vector<HandPose>& shapes, const SequenceStyle& style,
                  const Workspace& workspace, Random& random, std::vector<HandPose>& controls);

}  // namespace chromocap::poses::detail
