#include "tracker/ik_stage.h"

namespace chromocap::tracking {

Result<IkStage> IkStage::create(const HandModel& model, const CameraIntrinsics& camera,
                                const CorrespondenceConfig& correspondences,
                                const IkSolverConfig& solver, const IkCovariances& covariances,
                                bool temporal) {
  Result<CorrespondenceBuilder> b = CorrespondenceBuilder::create(model.mesh(), camera, correspondences);
  if (!b) return Status::error("tracker.correspondences: " + b.message());
  Result<IkSolver> s = IkSolver::create(model, camera, covariances, solver);
  if (!s) return Status::error("tracker.ik: " + s.message());
  return IkStage(std::move(b.value()), std::move(s.value()), temporal);
}

const IkResult& IkStage::solve(const PredictedRender& predicted, ConstIdImageView observed,
                               const ImageRegion& region, const HandPose& prior,
                               const std::optional<HandPose>& start) {
  constraints_.count = 0;
  builder_.build(predicted, observed, region, constraints_);
  IkProblem problem;
  problem.prior = prior;
  problem.start = start;
  if (temporal_) problem.previous = previous_;
  problem.constraints = constraints_.view();
  result_ = solver_.solve(problem);
  return result_;
}

}  // namespace chromocap::tracking
