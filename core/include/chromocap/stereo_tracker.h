// One hand seen by two cameras (§8.2.1; §6.1.2's pair of unsynchronised webcams).
//
// Each camera runs the whole single-camera pipeline of tracker.h on its own frame: region,
// §5.1 locate, classify, crop, tiny image, lookup, blend and placement, §5.3.3 pose-assisted
// colour, its own §4.3 correspondences and IK, and its own §5.3.5 white balance. The two
// answers are then fused in camera 1's frame:
//   prior q_p    the articulation and orientation of the view whose best lookup distance is
//                smaller (the higher confidence), with the wrist triangulated from the two
//                views' wrist rays (the midpoint of their closest approach): each view's
//                wrist lies on its own ray to within the IK's 2-D error, while its depth comes
//                from the crop size (§4.1) and is the part one camera gets wrong;
//   IK           StereoIkSolver on both views' constraints (each Tracker's last constraint set:
//                the vertex, its observed centroid and offset, in that view's pixels) with Q
//                about the fused prior and P about this tracker's previous answer (§4.3.1);
//                then `rounds - 1` times: the answer rendered in both cameras, correspondences
//                built afresh against each view's §5.3.3 patch map (Tracker::refinedPatches),
//                solved again from the answer (docs/IK.md's render-correspond-solve rounds; a
//                view's own constraints were chosen from its own prior, whose error they carry).
// When only one camera finds the glove, that view's answer (moved into camera 1's frame) is
// the prior and its constraints alone are solved.
//
// The time offset (FramePair::offsetNs = t_2 - t_1, up to 30 ms): camera 2 saw the hand at
// t_1 + offset. With `compensateOffset`, the solve poses camera 2's vertices at
// q (+) lag, lag = (offset / dt) (q1_t (-) q1_t-1), the constant-velocity motion of camera 1's
// own single-view answers of this pair and the last over their interval dt (camera 1's
// timestamps); camera 2's wrist ray and, when it wins the lookup, its prior are carried back by
// -lag before fusing. Camera 1 alone, not the stereo answers: a lag from the stereo answers'
// own motion feeds back and diverges at 30 ms. Without camera 1's last answer the lag is zero.
// Pairs more than maxOffsetNs apart use camera 1 alone.
//
// track() allocates nothing (the two Trackers and the solver are sized by create()).
#pragma once

#include "chromocap/camera.h"
#include "chromocap/colour_model.h"
#include "chromocap/database.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/io.h"
#include "chromocap/profile.h"
#include "chromocap/status.h"
#include "chromocap/stereo_ik_solver.h"
#include "chromocap/tracked_pose.h"
#include "chromocap/tracker.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

namespace chromocap {

struct StereoTrackerConfig {
  TrackerConfig view;        // each camera's single-view pipeline
  IkSolverConfig ik;         // the two-view solve
  IkCovariances covariances = defaultIkCovariances();
  bool temporal = true;          // §4.3.1 term P toward this tracker's previous answer
  bool compensateOffset = true;  // camera 2's constraints at q (+) lag (see above)
  int rounds = 2;                // two-view solves per pair, 1..5 (see above)
  std::int64_t maxOffsetNs = 30'000'000;  // |offset| above this: camera 1 alone

  Status validate() const;  // names the offending field
};

// The closest approach of two rays o_i + s_i d_i (d_i need not be unit).
struct RayClosestPoint {
  bool valid = false;      // false: (nearly) parallel rays, or the point behind a camera
  Vec3d midpoint = Vec3d::Zero();
  double gapMm = 0.0;      // distance between the two closest points
};
RayClosestPoint closestPointOfRays(const Vec3d& o0, const Vec3d& d0, const Vec3d& o1, const Vec3d& d1);

struct StereoDiagnostics {
  std::array<bool, kStereoViewCount> found{};  // each view's Tracker found the glove
  std::array<bool, kStereoViewCount> used{};   // its constraints went into the solve
  int priorView = -1;                          // whose articulation and orientation q_p took
  bool triangulated = false;                   // the wrist of q_p came from both rays
  double rayGapMm = 0.0;
  HandPose prior = HandPose::Zero();           // q_p, camera 1 frame
  PoseTangent lag = PoseTangent::Zero();       // applied to camera 2's vertices
  std::int64_t offsetNs = 0;
  IkResult ik;                                 // the last round's solve
  std::array<int, kStereoViewCount> constraints{};  // per view, in the last round
};

class StereoTracker {
 public:
  // The database, model, colours and garment must outlive the tracker (as for Tracker).
  static Result<std::unique_ptr<StereoTracker>> create(const StereoTrackerConfig& config,
                                                       const DatabaseView& database,
                                                       const HandModel& model,
                                                       const ColourModel& colours,
                                                       const Garment& garment,
                                                       const CameraIntrinsics& first,
                                                       const StereoCamera& second,
                                                       const Clock* clock = nullptr);

  // One pair: `second` was captured offsetNs after `first` (FramePair's sign). The pose,
  // joints and 2-D joints are camera 1's; the box and confidence are camera 1's view when it
  // found the glove, else camera 2's.
  TrackedPose track(const Frame& first, const Frame& second, std::int64_t offsetNs);
  void reset();
  ~StereoTracker();

  // Each camera's own single-view tracker and its last answer (in its own camera frame).
  Tracker& view(int i) { return *views_[static_cast<std::size_t>(i)]; }
  const TrackedPose& viewPose(int i) const { return viewPoses_[static_cast<std::size_t>(i)]; }
  const StereoDiagnostics& diagnostics() const { return diagnostics_; }
  const StereoCamera& rig() const { return rig_; }
  const CameraIntrinsics& camera() const { return first_; }

 private:
  struct Rounds;  // per view: a render and a correspondence builder (stereo_tracker.cpp)
  StereoTracker(const StereoTrackerConfig& config, const HandModel& model, const CameraIntrinsics& first,
                const StereoCamera& second, std::array<std::unique_ptr<Tracker>, kStereoViewCount> views,
                StereoIkSolver solver, std::unique_ptr<Rounds> rounds);
  HandPose solveAgain(const HandPose& q, StereoIkProblem& problem);
  PoseTangent lagFor(const TrackedPose& first, std::int64_t offsetNs) const;
  HandPose fusePrior(const PoseTangent& lag);
  void remember(const HandPose& q);

  StereoTrackerConfig config_;
  const HandModel& model_;
  CameraIntrinsics first_;
  StereoCamera rig_;
  std::array<std::unique_ptr<Tracker>, kStereoViewCount> views_;
  std::array<TrackedPose, kStereoViewCount> viewPoses_{};
  StereoIkSolver solver_;
  std::unique_ptr<Rounds> rounds_;
  std::optional<HandPose> previous_;   // q_h, camera 1 frame
  std::optional<HandPose> lastFirst_;  // camera 1's single-view answer of the last pair
  std::uint64_t lastFirstTimestampNs_ = 0;
  StereoDiagnostics diagnostics_;
};

}  // namespace chromocap
