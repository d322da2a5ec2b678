// Two-hand test sequences (issue 11): hand 0 wears the left glove, hand 1 the right one (the
// mirrored model, hand_model.h); each has its own pose at every time.
//   apart      each hand its own "medley" motion in its half of the desk workspace
//   crossing   the hands swap sides and back, the left hand 120 mm nearer the camera, so it
//              passes in front of the right one (occlusion) twice
//   touching   the hands come together until the thumbs and index fingers touch, and part
//   yoke       §7.1.4: both hands grip a virtual flight yoke (grasp-cylinder) and turn it
//              about the optical axis, +-35 degrees
//   trackball  §7.1.5: both hands pinch, rotate about a virtual vertical axis between them
//              (+-30 degrees) and move apart and together (the scaling gesture)
// The palms face the camera, thumbs toward the middle: the left hand at image right, the right
// hand at image left, as a user facing the camera holds them.
#pragma once

#include "chromocap/status.h"
#include "chromocap/types.h"
#include "sequence.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::poses {

using HandPair = std::array<HandPose, 2>;

class TwoHandSequence {
 public:
  // Unknown names (the message lists the valid ones), frameCount < 1 and fps <= 0 are refused.
  static Result<TwoHandSequence> make(std::string_view name, int frameCount, std::uint64_t seed,
                                      float fps = 30.f);
  static const std::vector<std::string>& names();

  const std::string& name() const { return name_; }
  int frameCount() const { return frameCount_; }
  float fps() const { return fps_; }
  // Both poses at any time, clamped to [0, duration]. Allocation-free.
  HandPair at(double timeSeconds) const;
  HandPair frame(int i) const { return at(i / static_cast<double>(fps_)); }

 private:
  enum class Kind { kApart, kCrossing, kTouching, kYoke, kTrackball };
  TwoHandSequence() = default;
  HandPair choreographed(double phase) const;  // phase 0..1 over the sequence

  std::string name_;
  Kind kind_ = Kind::kApart;
  int frameCount_ = 0;
  float fps_ = 30.f;
  std::optional<Sequence> apart_[2];  // kApart: one medley per hand
  HandPose shapeA_[2], shapeB_[2];    // the finger shapes the choreographies move between
};

}  // namespace chromocap::poses
