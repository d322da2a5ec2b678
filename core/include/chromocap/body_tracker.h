// The two-camera upper-body tracker of ch. 6 (§6.1.2, §6.3): per view the hand's stages —
// colour classification with adaptive white balance (§5.3.1, §5.3.5; WhiteBalanceTracker),
// the mean-shift crop and tiny image (§4.1.2), the Hamming lookup and the Eq. 4.1 blend
// (§4.1.4, §4.2), placement in the camera — then one inverse kinematics over both views with
// the pose prior (§6.3; body_ik.h), and the white balance re-estimated from the final pose.
//
// Per view v and frame:
//   region    the previous frame's posed body box grown by regionMargin (the whole frame on
//             the first frame and after a loss)
//   classify  WhiteBalanceTracker::classify (whiteBalance off: the initial W, fixed)
//   crop      meanShiftCrop in the region; normaliseToTiny -> HammingLookup -> blendNeighbours
//             -> placeInCamera -> the view's estimate, moved to the stage frame
//   prior     the views' estimates averaged (blendPoses, equal weights)
//   predict   the IK's start rendered in the view (patch ids, region viewport)
//   match     each classified pixel joins the nearer predicted patch of its colour (each
//             colour covers two patches, §3.3); per patch with enough pixels on both sides one
//             constraint: the visible vertex nearest the predicted centroid -> the observed
//             centroid (plus that vertex's offset from the predicted centroid)
//   ik        BodyIk over both views' constraints, prior (posePrior on) and previous frame,
//             started from the previous frame's pose; when that fits worse than retryRmsPx,
//             started again from the prior (constraints rebuilt from its render), the lower
//             energy kept
//   wb        the final pose rendered -> WhiteBalanceTracker::update
// posePrior off (§6.3's comparison): no prior term and no restart from it; the lookup only
// initialises the first frame after a loss.
// Buffers are sized by create(); track() allocates nothing.
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/body_rig.h"
#include "chromocap/colour_model.h"
#include "chromocap/database.h"
#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/io.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/status.h"

#include <array>
#include <cstdint>
#include <memory>

namespace chromocap {
namespace body {
struct BodyIkProblem;
struct BodyIkResult;
struct BodyConstraint;
class StageTimer;
}  // namespace body

struct BodyTrackerConfig {
  bool posePrior = true;
  bool whiteBalance = true;
  int ikIterations = 8;               // 1..50
  float regionMargin = 0.3f;          // 0..4
  int minPatchPixels = 12;            // per patch, observed and predicted (>= 1)
  int rerank = 300;                   // §4.2 K (1..2048)
  float constraintSigmaPx = 3.0f;
  float priorAngleRad = 0.5f;
  float retryRmsPx = 4.0f;            // above this fit, start again from the prior (posePrior)
  // §6.1.2's unsynchronised webcams: how much later than view 0 view 1's frames are taken, in
  // frame periods (the frame pairing's offset times the frame rate; 30 ms at 30 fps = 0.9).
  // Its constraints then act on the pose extrapolated from the previous frame (body_ik.h).
  float view1Lead = 0.0f;             // -2..2
  Status validate() const;            // names the field
};

struct BodyViewResult {
  bool found = false;
  Crop crop;
  ImageRegion region;       // where the view was classified
  BodyJoints2 joints2 = zeroJoints<BodyJoints2>();  // the final pose's joints in this view, px
  int constraints = 0;
};

// The stages of BodyTracker::track() whose wall time BodyTrackResult::stageNs holds (both views
// together): classify (WhiteBalanceTracker or the fixed-W classifier), lookup (crop, tiny image,
// Hamming search, blend, placement), constraints (the predicted renders and the matching, both
// hypotheses), ik (the solves), finish (the final render, white balance update, next region).
enum class BodyStage { kClassify, kLookup, kConstraints, kIk, kFinish };
inline constexpr int kBodyStageCount = 5;
const char* toString(BodyStage stage);

struct BodyTrackResult {
  bool found = false;       // at least one view saw the shirt
  BodyPose pose = BodyPose::Zero();     // stage frame
  BodyPose prior = BodyPose::Zero();    // the fused lookup estimate (stage frame)
  BodyJoints3 joints3 = zeroJoints<BodyJoints3>();  // stage frame, mm
  std::array<BodyViewResult, kBodyViews> views{};
  double ikRmsPx = 0.0;
  std::array<std::uint64_t, kBodyStageCount> stageNs{};  // zero without a Clock (create())
};

class BodyTracker {
 public:
  // The model, database bytes and frames must outlive the tracker. Fails (naming the cause) on
  // a bad config, a garment that is not a body garment, or a database without codes.
  static Result<std::unique_ptr<BodyTracker>> create(const BodyModel& model, const Garment& garment,
                                                     const ColourModel& colours, const Mat3f& initialWhiteBalance,
                                                     const DatabaseView& database, const StereoRig& rig,
                                                     const BodyTrackerConfig& config = {},
                                                     const Clock* clock = nullptr);
  ~BodyTracker();

  // Both views' frames (each of its camera's size). No allocation.
  BodyTrackResult track(const std::array<RgbImageView, kBodyViews>& frames);
  void reset();  // forget the previous frame (a new sequence)

  // View 1's lead (BodyTrackerConfig::view1Lead) from the next frame on, for cameras whose
  // offset drifts (the live session follows the pairing's running median). Clamped to -2..2;
  // a non-finite lead is ignored. No allocation.
  void setView1Lead(float lead);
  float view1Lead() const;

  // The current white balance of view v (for tests and tools).
  const Mat3f& whiteBalance(int view) const;

 private:
  struct Impl;
  explicit BodyTracker(std::unique_ptr<Impl> impl);
  body::BodyIkResult solveFrom(body::BodyIkProblem& problem, body::BodyConstraint* constraints,
                               std::array<int, kBodyViews>& counts, const BodyTrackResult& result,
                               body::StageTimer& timer);
  std::unique_ptr<Impl> impl_;
};

}  // namespace chromocap
