// §4.3 / §5.3.4 with more than one prior: the IK (every round) runs from a few hypotheses and
// the final pose whose rendering explains the classified colours best is the frame's answer.
//
// Why: the lookup is often unsure between two orientations, and in a fist the patch centroids
// do not pin the rotation, so the IK ends where its prior put it (docs/RESULTS.md, issue 8
// "Where the residual is"). Session 8 measured that the rotation search's answer helps in
// fists when it *replaces* the lookup's prior and hurts elsewhere; used as the IK's start only
// it changes nothing. So the prior is chosen per frame, with the evidence of the final pose:
// each hypothesis h is fitted as the lookup's prior is (rendered, pose-assisted colours from
// its rendering, IK with h as q_p and start, the later rounds from the answer), and its answer
// is scored against the *classified* colours (§5.3.1: they do not depend on any hypothesis,
// unlike the pose-assisted ones).
//
// Hypotheses (HypothesisConfig says which run), in this order:
//   kBlend         (a) Eq. 4.1's blend of the k neighbours, placed in the camera: today's q_p;
//   kOtherCluster  (b) when the neighbours' rotations split into two groups (geodesic angle to
//                  the first neighbour's rotation above clusterDeg starts the second group;
//                  each neighbour joins the nearer of the two first members) and the second
//                  group holds more than clusterShare of Eq. 4.1's weights, that group's
//                  Eq. 4.1 blend, placed as (a);
//   kPrevious      (c) the previous frame's final pose q_h (§4.3.1), moved by the crop's motion
//                  (its wrist's pixel shifted as the crop centre moved, at its depth);
//   kRotationSearch (d) the rotation search's best turn of (a) (rotation_search.h).
//
// Score of a pose (agreement()): over the hand's region, +1 per pixel whose rendered patch's
// colour is the classified colour, -1 per pixel where they differ (glove against background
// either way); background on both sides counts 0. Agreement is rewarded as well as
// disagreement charged, so a pose turned out of view does not win by covering fewer pixels.
// A hypothesis replaces (a) only when it beats (a)'s score by more than `margin` times the
// classified glove pixels in the region (replaces()): on exact renders a pose 0.5° off the
// truth scores 1-4.4% of the glove pixels below it (hypothesis_stage_test), so a margin asks
// for more than a fit's noise, and a switch on that noise every frame would be jitter. The
// default 3% (session 10; session 9's was 5%) lets the truth replace a pose 0.5° off in one
// of the test's six scenes; on the 17 runs it kept jitter within target where 5% lost medley
// seed 1's accuracy (docs/RESULTS.md, issue 8 "session 10").
//
// The order and the cost (Tracker::chooseHypothesis, tracker_hypotheses.cpp): (a) is fitted
// with all of TrackerConfig::ikRounds and scored on its answer's rendering, which is also the
// one §5.3.5 and the gate read. Only when that score is below fitBelow times the glove pixels
// are the others fitted, each with `rounds` IK rounds and scored on the rendering the next
// round would draw; one that replaces the best so far gets the remaining rounds from that
// rendering. Nothing is fitted twice: before a fit overwrites the refine stage's maps, the
// best fit's are kept here (keepRefined()), and the answer's IK result is the tracker's copy.
//
// Off by default (HypothesisConfig): with (b) and (c) it takes the 17 runs' mean 9.80 -> 7.52
// mm with no run worse, but adds about 0.8 ms to the frame's median (docs/RESULTS.md, issue 8
// "session 9" and "session 10").
#pragma once

#include "chromocap/camera.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/lookup.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/tracker.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>

namespace chromocap::tracking {

enum class HypothesisSource : std::uint8_t { kBlend = 0, kOtherCluster = 1, kPrevious = 2, kRotationSearch = 3 };
inline constexpr int kMaxHypotheses = 4;

// The rotation group the first (best) neighbour is not in: each neighbour's rotation (database
// frame) is compared with the first's and, when one is more than clusterRad away, with that
// one's; a neighbour joins the nearer. Writes the second group's neighbours (best first) to
// `out`; count 0 when the neighbours do not split. `weights` (empty, or one per neighbour:
// Eq. 4.1's) gives the group's share of their sum (0 without them). Allocation-free.
struct RotationGroup {
  std::size_t count = 0;
  float weightShare = 0.0f;
};
RotationGroup otherRotationGroup(const DatabaseView& database, std::span<const Neighbour> neighbours,
                                 float clusterRad, std::span<Neighbour> out,
                                 std::span<const float> weights = {});

class HypothesisStage {
 public:
  HypothesisStage(const HandModel& model, const CameraIntrinsics& camera, const Garment& garment,
                  const HypothesisConfig& config);

  // This frame's hypotheses after (a): (b) from `neighbours` (the k the blend used, `weights`
  // theirs in it) when config.otherCluster and the group's share is above clusterShare, (c) from `previous` (q_h) when config.previous, (d) `searched` when
  // config.rotationSearch and it is not (a) itself. referenceDepthMm and handScale are
  // placeInCamera's. Returns their count; hypothesis(i) / source(i) read them.
  int prepare(const DatabaseView& database, std::span<const Neighbour> neighbours,
              std::span<const float> weights, const Crop& crop,
              float referenceDepthMm, float handScale, const std::optional<HandPose>& previous,
              const HandPose& blended, const HandPose& searched);
  const HandPose& hypothesis(int i) const { return poses_[static_cast<std::size_t>(i)]; }
  HypothesisSource source(int i) const { return sources_[static_cast<std::size_t>(i)]; }

  // The score above of `renderedPatches` (a final pose's patch ids, frame-sized) against
  // `observedColours` (frame-sized colour ids) inside `region`; `glovePixels` gets the
  // classified glove pixels there. Higher is better.
  int agreement(ConstIdImageView renderedPatches, ConstIdImageView observedColours,
                const ImageRegion& region, int& glovePixels) const;
  // Whether a hypothesis scoring `candidate` replaces one scoring `kept` (the margin rule).
  bool replaces(int candidate, int kept, int glovePixels) const;

  // Whether (a)'s answer, scoring `kept`, explains the image so little that the others are
  // fitted: kept below fitBelow times the glove pixels (always at fitBelow 1).
  bool worthTrying(int kept, int glovePixels) const {
    return config_.fitBelow >= 1.0f || static_cast<float>(kept) < config_.fitBelow * static_cast<float>(glovePixels);
  }

  // IK rounds of each hypothesis after (a) before its score (config.rounds, at most ikRounds).
  int roundsBeforeScore(int ikRounds) const { return std::clamp(config_.rounds, 1, ikRounds); }

  // The crop of this frame's final pose: (c) of the next frame is moved from it.
  void remember(const Crop& crop) { lastCrop_ = crop; }

  // A copy of the refine stage's maps of the best fit so far, taken before another fit
  // overwrites them: `patches` frame-sized (read inside `region`), `regionColours` the
  // region's colours. keptPatches() is frame-sized, background outside the region;
  // keptColours() region-sized. Allocation-free (buffers sized at creation).
  void keepRefined(ConstIdImageView patches, ConstIdImageView regionColours, const ImageRegion& region);
  ConstIdImageView keptPatches() const { return keptPatches_.view(); }
  ConstIdImageView keptColours() const {
    return {keptColours_.view().data, keptColoursWidth_, keptColoursHeight_, keptColours_.width()};
  }

 private:
  HandPose previousAtCrop(const HandPose& previous, const Crop& crop) const;

  const HandModel& model_;
  CameraIntrinsics camera_;
  HypothesisConfig config_;
  std::array<std::uint8_t, kPatchCount + 1> patchColour_{};  // patch id -> colour id, 0 -> 0
  std::array<HandPose, kMaxHypotheses> poses_;
  std::array<HypothesisSource, kMaxHypotheses> sources_{};
  std::array<Neighbour, kMaxNeighbours> group_{};
  std::optional<Crop> lastCrop_;
  Image<std::uint8_t> keptPatches_;
  Image<std::uint8_t> keptColours_;
  ImageRegion keptWritten_;  // keptPatches_ is background outside it
  int keptColoursWidth_ = 0, keptColoursHeight_ = 0;
};

}  // namespace chromocap::tracking
