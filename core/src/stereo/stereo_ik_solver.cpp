// §4.3 / §8.2.1: Gauss-Newton on both views' constraints (stereo_ik_solver.h). The loop is
// IkSolver's, shared through ik/ik_gauss_newton.h; only the constraint sums run over two cameras.
#include "chromocap/stereo_ik_solver.h"

#include "ik/ik_gauss_newton.h"

#include <string>
#include <utility>

namespace chromocap {

Result<StereoIkSolver> StereoIkSolver::create(const HandModel& model, const CameraIntrinsics& first,
                                              const StereoCamera& second, const IkCovariances& covariances,
                                              const IkSolverConfig& config) {
  if (Status s = config.validate(); !s) return s;
  if (Status s = validateIkCovariances(covariances); !s) return s;
  for (const auto& [camera, name] : {std::pair{&first, "camera"}, std::pair{&second.camera, "camera2"}}) {
    if (camera->width <= 0 || camera->height <= 0 || !(camera->fx > 0.0) || !(camera->fy > 0.0))
      return Status::error(std::string(name) + ": width, height, fx and fy must be positive");
  }
  if (!second.rotation.allFinite() || !second.translation.allFinite() ||
      (second.rotation.transpose() * second.rotation - Mat3d::Identity()).norm() > 1e-6)
    return Status::error("stereo: rotation must be orthonormal and translation finite");
  return StereoIkSolver(model, first, second, covariances, config);
}

StereoIkSolver::StereoIkSolver(const HandModel& model, const CameraIntrinsics& first,
                               const StereoCamera& second, const IkCovariances& covariances,
                               const IkSolverConfig& config)
    : kinematics_(model, first, second), config_(config), information_(ikInformation(covariances)) {}

namespace {

// Both cameras' constraints for the shared loop (ik_gauss_newton.h); view 1 sees q (+) lag.
struct TwoViews {
  TwoViewKinematics& kinematics;
  const Eigen::Matrix2d& information;
  const StereoIkProblem& problem;

  void setPose(const HandPose& q) { kinematics.setPose(q, problem.lag); }
  std::span<const IkConstraint> constraints(int v) const {
    return problem.views[static_cast<std::size_t>(v)].constraints;
  }
  void addCosts(ik::Energy& e) const {
    for (int v = 0; v < kStereoViewCount; ++v)
      ik::addConstraintCosts(constraints(v), kinematics.camera(v), information,
                             [this, v](int vertex) { return kinematics.point(v, vertex); }, e);
  }
  void addNormals(ik::Normal& h, PoseTangent& g) const {
    for (int v = 0; v < kStereoViewCount; ++v)
      ik::addConstraintNormals(
          constraints(v), kinematics.camera(v), information,
          [this, v](int vertex) { return kinematics.point(v, vertex); },
          [this, v](int vertex, const Vec3d&) {
            return ik::gatherColumns(kinematics.pixelJacobian(v, vertex), kinematics.vertexDofs(vertex));
          }, h, g);
  }
};

}  // namespace

IkResult StereoIkSolver::solve(const StereoIkProblem& p) {
  const HandModel& model = kinematics_.model();
  for (const StereoIkView& view : p.views) {
    if (ik::hasBadVertex(view.constraints, kinematics_.vertexCount())) {
      IkResult out;
      out.pose = model.clampToLimits(p.prior);
      out.status = IkStatus::kBadVertex;
      return out;
    }
  }
  TwoViews views{kinematics_, information_.constraint, p};
  return ik::gaussNewton(model, config_, p.start ? *p.start : p.prior,
                         ik::PoseTerms{p.prior, p.previous, information_}, views);
}

}  // namespace chromocap
