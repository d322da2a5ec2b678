// §4.3 / §5.3.4 step 4: correspondences between the predicted render and the observed patch
// map, then Gauss-Newton on Eq. 4.2 with the prior q_p and, with the temporal stage, the
// previous frame's pose q_h (§4.3.1). The history is cleared on loss: the first frame after it
// uses no q_h. With SilhouetteConfig on, the solve also takes the outline constraints of
// ik_silhouette.h, after the centroids' (same residual, their own weight).
#pragma once

#include "chromocap/ik_correspondences.h"
#include "chromocap/ik_solver.h"
#include "chromocap/ik_prior_spread.h"
#include "chromocap/ik_silhouette.h"
#include "chromocap/lookup.h"
#include "chromocap/status.h"

#include <optional>
#include <span>

namespace chromocap::tracking {

class IkStage {
 public:
  static Result<IkStage> create(const HandModel& model, const CameraIntrinsics& camera,
                                const CorrespondenceConfig& correspondences,
                                const IkSolverConfig& solver, const IkCovariances& covariances,
                                bool temporal, double priorSpreadGain = 0.0,
                                const SilhouetteConfig& silhouette = {});

  // Refines `prior` (q_p) from the patch centroids of `observed` (frame-sized patch ids)
  // against `predicted` (q_p rasterized), inside `region`.
  // `start`: where Gauss-Newton starts (a later round's: the last round's answer); none: q_p.
  const IkResult& solve(const PredictedRender& predicted, ConstIdImageView observed,
                        const ImageRegion& region, const HandPose& prior,
                        const std::optional<HandPose>& start = std::nullopt);
  // §4.3 Q for this frame's solves: Q + priorSpreadGain * the neighbours' spread about their
  // blend (ik_prior_spread.h). Without a call (or with gain 0) the solves use Q.
  // `neighbours` and `weights` are those `blend` was made of (BlendStage: Eq. 4.1's, or
  // re-weighted by q_h), `placed` is it in the camera.
  void setPriorSpread(const DatabaseView& database, std::span<const Neighbour> neighbours,
                      std::span<const float> weights, const HandPose& blend, const HandPose& placed);
  // The final pose of this frame becomes q_h of the next one.
  void remember(const HandPose& q) { previous_ = q; }
  void forget() { previous_.reset(); }
  // q_h: the last frame's final pose, none after a loss or without the temporal stage.
  std::optional<HandPose> previous() const { return temporal_ ? previous_ : std::nullopt; }
  // The last solve's centroid constraints (the silhouette's are not in the set).
  const IkConstraintSet& constraints() const { return constraints_; }
  // The last solve's silhouette constraints (0 with the term off).
  int silhouetteCount() const { return silhouetteCount_; }

 private:
  IkStage(CorrespondenceBuilder builder, IkSolver solver, bool temporal, const PoseCovariance& prior,
          double priorSpreadGain, std::optional<SilhouetteBuilder> silhouette)
      : builder_(std::move(builder)),
        solver_(std::move(solver)),
        silhouette_(std::move(silhouette)),
        temporal_(temporal),
        prior_(prior),
        priorSpreadGain_(priorSpreadGain) {}

  CorrespondenceBuilder builder_;
  IkSolver solver_;
  std::optional<SilhouetteBuilder> silhouette_;  // none: the term is off
  bool temporal_;
  PoseCovariance prior_;            // Q
  double priorSpreadGain_;
  bool framePrior_ = false;         // setPriorSpread() was called for this frame
  PoseCovariance priorInformation_; // (Q + gain S)^-1 of this frame
  std::array<HandPose, kMaxNeighbours> neighbourPoses_;
  std::optional<HandPose> previous_;
  IkConstraintSet constraints_;
  // The solve's constraints: the centroids', then the silhouette's.
  std::array<IkConstraint, kMaxIkConstraints + kMaxSilhouettePoints> all_{};
  int silhouetteCount_ = 0;
  IkResult result_;
};

}  // namespace chromocap::tracking
