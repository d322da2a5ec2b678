// §4.3 / §4.3.1: Gauss-Newton pose refinement (see ik_solver.h for the update and its choices).
#include "chromocap/ik_solver.h"

#include "ik/ik_gauss_newton.h"

#include <string>

namespace chromocap {

Status IkSolverConfig::validate() const {
  if (iterations < 1 || iterations > 100)
    return Status::error("ik.iterations: " + std::to_string(iterations) + " is outside 1..100");
  if (maxStepHalvings < 0 || maxStepHalvings > 20)
    return Status::error("ik.max_step_halvings: " + std::to_string(maxStepHalvings) +
                         " is outside 0..20");
  return Status::ok();
}

const char* toString(IkStatus status) {
  switch (status) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kBadVertex: return "constraint vertex outside the mesh";
    case IkStatus::kSingular: return "normal equations not positive definite";
  }
  return "unknown";
}

Result<IkSolver> IkSolver::create(const HandModel& model, const CameraIntrinsics& camera,
                                  const IkCovariances& covariances, const IkSolverConfig& config) {
  if (Status s = config.validate(); !s) return s;
  if (Status s = validateIkCovariances(covariances); !s) return s;
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0.0) || !(camera.fy > 0.0))
    return Status::error("camera: width, height, fx and fy must be positive");
  return IkSolver(model, camera, covariances, config);
}

IkSolver::IkSolver(const HandModel& model, const CameraIntrinsics& camera,
                   const IkCovariances& covariances, const IkSolverConfig& config)
    : kinematics_(model), camera_(camera), config_(config), information_(ikInformation(covariances)) {}

namespace {

// One camera's constraints for the shared loop (ik_gauss_newton.h).
struct OneView {
  IkKinematics& kinematics;
  const CameraIntrinsics& camera;
  const Eigen::Matrix2d& information;
  std::span<const IkConstraint> constraints;

  void setPose(const HandPose& q) { kinematics.setPose(q); }
  Vec3d point(int v) const { return kinematics.vertex(v); }
  void addCosts(ik::Energy& e) const {
    ik::addConstraintCosts(constraints, camera, information, [this](int v) { return point(v); }, e);
  }
  void addNormals(ik::Normal& h, PoseTangent& g) const {
    ik::addConstraintNormals(
        constraints, camera, information, [this](int v) { return point(v); },
        [this](int v, const Vec3d& p) {
          return ik::sparsePixelJacobian(projectionJacobian(camera, p), kinematics.vertexJacobian(v),
                                         kinematics.vertexDofs(v));
        },
        h, g);
  }
};

}  // namespace

IkResult IkSolver::solve(const IkProblem& p) {
  const HandModel& model = kinematics_.model();
  if (ik::hasBadVertex(p.constraints, kinematics_.vertexCount())) {
    IkResult out;
    out.pose = model.clampToLimits(p.prior);
    out.status = IkStatus::kBadVertex;
    return out;
  }
  OneView view{kinematics_, camera_, information_.constraint, p.constraints};
  return ik::gaussNewton(model, config_, p.start ? *p.start : p.prior,
                         ik::PoseTerms{p.prior, p.previous, information_, p.priorInformation}, view);
}

}  // namespace chromocap
