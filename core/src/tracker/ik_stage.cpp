#include "tracker/ik_stage.h"

#include <algorithm>

namespace chromocap::tracking {

Result<IkStage> IkStage::create(const HandModel& model, const CameraIntrinsics& camera,
                                const CorrespondenceConfig& correspondences,
                                const IkSolverConfig& solver, const IkCovariances& covariances,
                                bool temporal, double priorSpreadGain,
                                const SilhouetteConfig& silhouette) {
  Result<CorrespondenceBuilder> b = CorrespondenceBuilder::create(model.mesh(), camera, correspondences);
  if (!b) return Status::error("tracker.correspondences: " + b.message());
  Result<IkSolver> s = IkSolver::create(model, camera, covariances, solver);
  if (!s) return Status::error("tracker.ik: " + s.message());
  std::optional<SilhouetteBuilder> outline;
  if (silhouette.enabled()) {
    Result<SilhouetteBuilder> o = SilhouetteBuilder::create(model.mesh(), camera, silhouette);
    if (!o) return Status::error("tracker." + o.message());
    outline.emplace(std::move(o.value()));
  }
  return IkStage(std::move(b.value()), std::move(s.value()), temporal, covariances.prior,
                 priorSpreadGain, std::move(outline));
}

void IkStage::setPriorSpread(const DatabaseView& database, std::span<const Neighbour> neighbours,
                             std::span<const float> weights, const HandPose& blend,
                             const HandPose& placed) {
  const std::size_t n = std::min({neighbours.size(), weights.size(), kMaxNeighbours});
  framePrior_ = priorSpreadGain_ > 0.0 && n > 1;
  if (!framePrior_) return;
  for (std::size_t i = 0; i < n; ++i) neighbourPoses_[i] = database.pose(neighbours[i].index);
  const PoseCovariance s = neighbourSpread(std::span<const HandPose>(neighbourPoses_).first(n),
                                           weights.first(n), blend, placed);
  priorInformation_ = priorInformation(prior_, s, priorSpreadGain_);
}

const IkResult& IkStage::solve(const PredictedRender& predicted, ConstIdImageView observed,
                               const ImageRegion& region, const HandPose& prior,
                               const std::optional<HandPose>& start) {
  constraints_.count = 0;
  builder_.build(predicted, observed, region, constraints_);
  std::copy_n(constraints_.items.begin(), constraints_.count, all_.begin());
  silhouetteCount_ = 0;
  if (silhouette_) {
    silhouetteCount_ = silhouette_->build(predicted, observed, region,
                                          std::span<IkConstraint>(all_).subspan(static_cast<std::size_t>(constraints_.count)));
  }
  IkProblem problem;
  problem.prior = prior;
  problem.start = start;
  if (temporal_) problem.previous = previous_;
  problem.constraints = std::span<const IkConstraint>(all_.data(),
                                                      static_cast<std::size_t>(constraints_.count + silhouetteCount_));
  problem.priorInformation = framePrior_ ? &priorInformation_ : nullptr;
  result_ = solver_.solve(problem);
  return result_;
}

}  // namespace chromocap::tracking
