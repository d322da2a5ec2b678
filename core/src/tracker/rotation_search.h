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
//   q_p itself; q_p with the previous frame's rotation (§4.3.1, when there is a q_h); the
//   neighbours' rotations (below); then, when stepDeg > 0, `levels` rounds of ±step about the
//   camera's x, y and z axes around the best so far, the step halved each round.
// The best becomes the prior and the start of the IK, which then refines it (the centroids
// pull the fingers and the fine rotation). The count of renders is bounded (2 +
// neighbourCandidates + 6 x levels),
// buffers are sized at creation, and search() allocates nothing.
//
// Session 8 (docs/RESULTS.md, issue 8 "session 8") adds, each switched by RotationSearchConfig:
//  - score kRotationPatches: only the *rotation patches* are rendered and scored. A rotation
//    patch is one whose vertices all hang on the palm bone (rotationPatches(): derived from
//    the mesh's skinning, so for the glove the ten back-of-hand and palm-side patches); its
//    pixels move with the global pose and not with any finger angle, so a candidate cannot buy
//    a better score by moving where the prior's (possibly wrong) fingers land. They are
//    rendered alone (a sub-mesh of their own vertices: fewer to project and set up), not
//    behind the prior's fingers, which may be wrong. A rendered pixel scores -1 where the
//    classified colour agrees, 0 where it is a colour that only finger patches wear (the
//    garment says which: a finger in front of the palm is no evidence about the palm's turn)
//    and +1 otherwise; a pixel the palm does not cover scores +1 where its colour is worn only
//    by rotation patches (the palm is there) and 0 otherwise. Agreement is rewarded, not only
//    disagreement charged, so turning the palm out of view scores about 0, not a win.
//    (Tried and dropped: the same +-1 over the rotation patches' pixels of the *whole* prior's
//    rendering, fingers in front. With the prior's fingers wrong, rotation_search_test's
//    scenes came to 9.8° on average from 15°, no better than the all-colour score's 9.8°.)
//  - neighbourCandidates: the rotations of the k nearest neighbours (setNeighbours(), placed in
//    the camera as the blend is) are candidates after q_h, best-ranked first, one within 2° of
//    an earlier candidate skipped: their spread is where the lookup is unsure of the rotation.
//  - searchBelowPatches n > 0: the search runs only when fewer than n rotation patches are
//    visible (>= 40 full-resolution pixels, CorrespondenceConfig's default half-weight count) in
//    the prior's rendering. With n or more the IK has palm centroids that pin the rotation, and
//    the prior is handed on untouched (searched() is false).
//
// Off by default (RotationSearchConfig::enabled() is false). Measured on the 20k database
// (docs/RESULTS.md, issue 8 "session 7" and "session 8"): both scores fix the fist frames'
// drift (open-close at seed 5 20.9 -> 11.4 mm with all colours, 10.9 with the rotation
// patches) and both make other sequences clearly worse (medley at seed 5 10.7 -> 14.6 / 14.3
// mm, rigid at seed 11 15.5 -> 18.6 with the rotation patches), so the loss is not the score
// trading the fingers for the rotation; the neighbours' candidates change little, and
// searchBelowPatches never fires at n <= 5 (every frame shows >= 5 palm-slab patches). 14
// renders at half resolution cost ~2.7 ms of CPU a frame with the whole mesh (session 7).
#pragma once

#include "chromocap/camera.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/database.h"
#include "chromocap/image.h"
#include "chromocap/lookup.h"
#include "chromocap/mesh.h"
#include "chromocap/rasterizer.h"
#include "chromocap/tracker.h"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace chromocap::tracking {

// Indexed by patch id (0, background, is false): the patches all of whose triangles' vertices
// are skinned to the palm bone, i.e. whose place depends on the global pose alone.
std::array<bool, kPatchCount + 1> rotationPatches(const Mesh& mesh);

class RotationSearch {
 public:
  RotationSearch(const HandModel& model, const CameraIntrinsics& camera, const Garment& garment,
                 const RotationSearchConfig& config);

  // The k neighbours' rotations as candidates for the next search(), as turns of `placed` (the
  // prior: `blend` placed in the camera by placeInCamera). Keeps at most
  // config.neighbourCandidates; no allocation.
  void setNeighbours(const DatabaseView& database, std::span<const Neighbour> neighbours,
                     const HandPose& blend, const HandPose& placed);

  // The candidate rotation of `prior` whose rendering best matches `observedColours`
  // (frame-sized colour ids, read inside `region` only); `previous` is q_h or none.
  const HandPose& search(const HandPose& prior, const std::optional<HandPose>& previous,
                         ConstIdImageView observedColours, const ImageRegion& region);

  // Of the last search: the mismatching pixels (at the search's resolution) of q_p and of
  // the answer, and which candidate won (0: q_p, 1: q_h's rotation, then the neighbours', then
  // the axis steps); whether it ran past the prior (searchBelowPatches) and the rotation
  // patches visible in the prior's rendering.
  int priorCost() const { return priorCost_; }
  bool searched() const { return searched_; }
  int visibleRotationPatches() const { return visibleRotationPatches_; }
  int bestCost() const { return bestCost_; }
  int bestCandidate() const { return bestCandidate_; }

 private:
  // Renders the base mesh turned by `turn` about centre_ and returns its score (lower is better).
  int cost(const Mat3f& turn, ConstIdImageView observed);
  // Renders `mesh` posed as `from` turned by `turn` about centre_ into patchIds_.
  bool renderTurned(const Mesh& mesh, const PosedMesh& from, PosedMesh& moved, const Mat3f& turn);
  int countVisibleRotationPatches() const;
  // Scores `turn` and keeps it if it beats the best so far.
  void tryTurn(const Mat3f& turn, ConstIdImageView observed, int candidate, Mat3f& bestTurn);
  HandPose turned(const HandPose& q, const Mat3f& turn) const;

  const HandModel& model_;
  RotationSearchConfig config_;
  CameraIntrinsics small_;
  Rasterizer rasterizer_;
  PosedMesh base_;   // q_p posed
  PosedMesh moved_;  // a candidate
  Image<std::uint8_t> patchIds_;  // small_-sized
  std::array<std::uint8_t, kPatchCount + 1> patchColour_{};  // patch id -> colour id, 0 -> 0
  std::array<bool, kPatchCount + 1> rotationPatch_{};
  // kRotationPatches: the rotation patches' sub-mesh, its vertices' indices in the whole mesh, and
  // per colour id whether only finger patches / only rotation patches wear it.
  Mesh palmMesh_;
  std::vector<std::uint32_t> palmVertex_;
  PosedMesh palmBase_, palmMoved_;
  std::array<bool, kColourCount + 1> fingerColour_{}, palmColour_{};
  std::array<Mat3f, kMaxNeighbours> neighbourTurns_{};
  int neighbourTurnCount_ = 0;
  ImageRegion view_;  // the region at the search's resolution
  Vec3f centre_ = Vec3f::Zero();
  HandPose best_ = HandPose::Zero();
  int priorCost_ = 0, bestCost_ = 0, bestCandidate_ = 0, visibleRotationPatches_ = 0;
  bool searched_ = false;
};

}  // namespace chromocap::tracking
