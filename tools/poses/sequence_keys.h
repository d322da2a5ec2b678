// Control-point generation for the test sequences (sequence.h). Private to tools/poses.
#pragma once

#include "prng.h"
#include "sequence.h"

#include <cstdint>
#include <vector>

namespace chromocap::poses::detail {

// The hand-frame point whose camera-frame position the spline carries (mm).
Vec3f handCentre();

// The sequences' generator (prng.h): xoshiro256** seeded by a SplitMix64 stream, with
// below(n) by scaling, so the sequences do not depend on the standard library's distributions.
class Random : public prng::Xoshiro256StarStar {
 public:
  explicit Random(std::uint64_t seed) : Xoshiro256StarStar(seed, prng::Seeding::kSplitMixStream) {}
  int below(int n) { return belowScaled(n); }  // 0 .. n-1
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
