// §4.3 / §5.3.4: the prior's global rotation chosen by analysis-by-synthesis before the IK.
//
// Why: the blended k-NN prior's rotation is 12-30° off (25 orientations per articulation in
// the database), and the IK's patch-centroid constraints pin the rotation only where the hand
// is open; in a fist the knuckle centroids leave it free, the prior's Q holds it where the
// lookup put it, and over ~10 frames that wrong rotation wins (docs/RESULTS.md, "Where the
// residual is"). The rotation changes *which* pixels each colour covers, not only where each
// patch's centroid lies, so the whole id map says more about it than the centroids do: the
// thesis compares id maps to look a pose up (§4.1.3, §4.2), and §5.3.2-§5.3.3 rasterize the
// pose estimate to compare it with the image. This stage does the same for a few rotations.
//
// Per frame: the prior q_p is posed once; each candidate turns that posed mesh rigidly about
// its centroid (so the hand stays where the crop put it) and is rasterized at 1/downscale of
// the frame's resolution inside the hand's region; its colour map is compared pixel by pixel
// with the classified colours (a pixel whose rendered and observed colour ids differ,
// background included, costs 1). Candidates, in this order (a tie keeps the earlier one):
//   q_p itself; q_p with the previous frame's rotation (§4.3.1, when there is a q_h); then
//   `levels` rounds of ±step about the camera's x, y and z axes around the best so far, the
//   step halved each round.
// The best becomes the prior and the start of the IK, which then refines it (the centroids
// pull the fingers and the fine rotation). The count of renders is fixed (2 + 6 x levels),
// buffers are sized at creation, and search() allocates nothing.
//
// Off by default (TrackerConfig::rotationSearch.stepDeg = 0; `chromocap evaluate
// --rotation-search-deg 12`). Measured on the 20k database (docs/RESULTS.md, issue 8 "session
// 7"): it fixes the fist frames' drift (open-close at seed 5 20.9 -> 11.4 mm) but makes medley
// at seed 5 clearly worse (10.7 -> 14.6 mm: a candidate that matches the colours better by a
// few pixels is not a better rotation when the pose's fingers are wrong), and 14 renders at
// half resolution cost ~2.7 ms of CPU a frame, over the 4 ms budget.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/mesh.h"
#include "chromocap/rasterizer.h"
#include "chromocap/tracker.h"

#include <array>
#include <cstdint>
#include <optional>

namespace chromocap::tracking {

class RotationSearch {
 public:
  RotationSearch(const HandModel& model, const CameraIntrinsics& camera, const Garment& garment,
                 const RotationSearchConfig& config);

  // The candidate rotation of `prior` whose rendering best matches `observedColours`
  // (frame-sized colour ids, read inside `region` only); `previous` is q_h or none.
  const HandPose& search(const HandPose& prior, const std::optional<HandPose>& previous,
                         ConstIdImageView observedColours, const ImageRegion& region);

  // Of the last search: the mismatching pixels (at the search's resolution) of q_p and of
  // the answer, and which candidate won (0: q_p, 1: q_h's rotation, then the axis steps).
  int priorCost() const { return priorCost_; }
  int bestCost() const { return bestCost_; }
  int bestCandidate() const { return bestCandidate_; }

 private:
  // Renders the base mesh turned by `turn` about centre_ and returns its mismatch count.
  int cost(const Mat3f& turn, ConstIdImageView observed);
  HandPose turned(const HandPose& q, const Mat3f& turn) const;

  const HandModel& model_;
  RotationSearchConfig config_;
  CameraIntrinsics small_;
  Rasterizer rasterizer_;
  PosedMesh base_;   // q_p posed
  PosedMesh moved_;  // a candidate
  Image<std::uint8_t> patchIds_;  // small_-sized
  std::array<std::uint8_t, kPatchCount + 1> patchColour_{};  // patch id -> colour id, 0 -> 0
  ImageRegion view_;  // the region at the search's resolution
  Vec3f centre_ = Vec3f::Zero();
  HandPose best_ = HandPose::Zero();
  int priorCost_ = 0, bestCost_ = 0, bestCandidate_ = 0;
};

}  // namespace chromocap::tracking
