// §4.3 / §5.3.4 step 4: correspondences between the predicted render and the observed patch
// map, then Gauss-Newton on Eq. 4.2 with the prior q_p and, with the temporal stage, the
// previous frame's pose q_h (§4.3.1). The history is cleared on loss: the first frame after it
// uses no q_h.
#pragma once

#include "chromocap/ik_correspondences.h"
#include "chromocap/ik_solver.h"
#include "chromocap/status.h"

#include <optional>

namespace chromocap::tracking {

class IkStage {
 public:
  static Result<IkStage> create(const HandModel& model, const CameraIntrinsics& camera,
                                const CorrespondenceConfig& correspondences,
                                const IkSolverConfig& solver, const IkCovariances& covariances,
                                bool temporal);

  // Refines `prior` (q_p) from the patch centroids of `observed` (frame-sized patch ids)
  // against `predicted` (q_p rasterized), inside `region`.
  // `start`: where Gauss-Newton starts (a later round's: the last round's answer); none: q_p.
  const IkResult& solve(const PredictedRender& predicted, ConstIdImageView observed,
                        const ImageRegion& region, const HandPose& prior,
                        const std::optional<HandPose>& start = std::nullopt);
  // The final pose of this frame becomes q_h of the next one.
  void remember(const HandPose& q) { previous_ = q; }
  void forget() { previous_.reset(); }
  const IkConstraintSet& constraints() const { return constraints_; }

 private:
  IkStage(CorrespondenceBuilder builder, IkSolver solver, bool temporal)
      : builder_(std::move(builder)), solver_(std::move(solver)), temporal_(temporal) {}

  CorrespondenceBuilder builder_;
  IkSolver solver_;
  bool temporal_;
  std::optional<HandPose> previous_;
  IkConstraintSet constraints_;
  IkResult result_;
};

}  // namespace chromocap::tracking
