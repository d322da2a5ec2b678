// Test sequences for the simulator and the evaluation, named after Figure 6-7: "rigid",
// "open-close", "jiggle", "alphabet", "medley". Each is a smooth motion through library poses
// (pose_library.h) with global motion inside a desk workspace (§6.1.1, ~60 x 50 x 30 cm).
//
// Motion model: a uniform cubic B-spline whose control points are hand poses. A B-spline
// point is a convex combination of four control points (blendPoses), so the motion is C2
// smooth, every joint angle stays within the joint limits that hold for the control points,
// and the hand centre stays inside any convex region that holds the control centres. The
// spline interpolates the translation of a fixed hand-frame point (the "hand centre", near the
// knuckles) rather than the wrist, and the control centres are kept where a sphere around it
// that holds a whole hand of up to kMaxHandLengthMm stays in the default 640x480 view
// (camera.h) with kViewMarginPx to spare: so the whole hand is in view in every frame.
#pragma once

#include "chromocap/status.h"
#include "pose_file.h"
#include "chromocap/types.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::poses {

struct Workspace {
  Vec3f centre{0, 0, 700};  // mm, camera frame
  Vec3f size{600, 500, 300};
};

inline constexpr float kMaxHandLengthMm = 230.0f;
inline constexpr float kViewMarginPx = 8.0f;

class Sequence {
 public:
  // `seed` makes the sequence deterministic. Unknown names, frameCount < 1 or fps <= 0 are
  // refused with a message (for a name: listing the valid ones).
  static Result<Sequence> make(std::string_view name, int frameCount, std::uint64_t seed,
                               float fps = 30.f, const Workspace& workspace = {});
  static const std::vector<std::string>& names();
  // A user's recorded motion (pose_file.h): one frame per pose at the file's fps, linearly
  // interpolated (slerp for the rotation) between frames. Without global columns the hand
  // moves as the "medley" sequence of `seed` does, with the file's finger angles.
  static Sequence fromPoses(std::string name, const PoseFile& file, std::uint64_t seed,
                            const Workspace& workspace = {});

  const std::string& name() const { return name_; }
  int frameCount() const { return frameCount_; }
  float fps() const { return fps_; }
  double durationSeconds() const { return frameCount_ / static_cast<double>(fps_); }

  // The pose at any time (sub-frame times for motion blur); clamped to [0, duration].
  // Allocation-free.
  HandPose at(double timeSeconds) const;
  HandPose frame(int i) const { return at(i / static_cast<double>(fps_)); }

 private:
  Sequence() = default;
  HandPose splineAt(double t) const;  // the B-spline of controls_ at t (clamped by at())

  std::string name_;
  int frameCount_ = 0;
  float fps_ = 30.f;
  double keyInterval_ = 1.0;        // seconds between B-spline knots
  std::vector<HandPose> controls_;  // q[0..2] holds the hand centre, not the wrist
  std::vector<HandPose> frames_;    // fromPoses: the file's poses (empty for built-in sequences)
  bool framesHaveGlobal_ = false;
};

}  // namespace chromocap::poses
