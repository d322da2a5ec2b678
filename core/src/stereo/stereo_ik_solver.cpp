// §4.3 / §8.2.1: Gauss-Newton on both views' constraints (stereo_ik_solver.h). The loop is
// IkSolver's (ik_solver.cpp); only the constraint sums run over two cameras.
#include "chromocap/stereo_ik_solver.h"

#include "chromocap/rasterizer.h"
#include "ik/ik_pose_term.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <string>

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
    : kinematics_(model, first, second), config_(config) {
  constraintInformation_ = covariances.constraint.inverse();
  priorInformation_ = covariances.prior.llt().solve(PoseCovariance::Identity());
  temporalInformation_ = covariances.temporal.llt().solve(PoseCovariance::Identity());
  priorInformation_ = 0.5 * (priorInformation_ + priorInformation_.transpose()).eval();
  temporalInformation_ = 0.5 * (temporalInformation_ + temporalInformation_.transpose()).eval();
}

StereoIkSolver::Energy StereoIkSolver::energy(const HandPose& q, const StereoIkProblem& problem) {
  kinematics_.setPose(q, problem.lag);
  Energy e;
  for (int v = 0; v < kStereoViewCount; ++v) {
    const StereoIkView& view = problem.views[static_cast<std::size_t>(v)];
    const CameraIntrinsics& camera = kinematics_.camera(v);
    for (const IkConstraint& c : view.constraints) {
      const Vec3d p = kinematics_.point(v, c.vertex);
      if (p.z() < kNearPlaneMm) continue;  // behind this camera: no projection, no constraint
      const Vec2d r = c.target().cast<double>() - camera.project(p);
      e.cost += c.weight * r.dot(constraintInformation_ * r);
      e.squaredPx += r.squaredNorm();
      ++e.used;
    }
  }
  e.cost += ik::poseTermCost(q, problem.prior, priorInformation_);
  if (problem.previous) e.cost += ik::poseTermCost(q, *problem.previous, temporalInformation_);
  return e;
}

bool StereoIkSolver::step(const HandPose& q, const StereoIkProblem& problem, PoseTangent& delta) {
  kinematics_.setPose(q, problem.lag);
  ik::Normal h = ik::Normal::Zero();
  PoseTangent g = PoseTangent::Zero();
  for (int v = 0; v < kStereoViewCount; ++v) {
    const StereoIkView& view = problem.views[static_cast<std::size_t>(v)];
    const CameraIntrinsics& camera = kinematics_.camera(v);
    for (const IkConstraint& c : view.constraints) {
      const Vec3d p = kinematics_.point(v, c.vertex);
      if (p.z() < kNearPlaneMm) continue;
      const PixelJacobian j = kinematics_.pixelJacobian(v, c.vertex);
      const Vec2d r = c.target().cast<double>() - camera.project(p);
      const Eigen::Matrix<double, kDofCount, 2> jw =
          j.transpose() * (static_cast<double>(c.weight) * constraintInformation_);
      h.noalias() += jw * j;
      g.noalias() += jw * r;
    }
  }
  ik::addPoseTerm(q, problem.prior, priorInformation_, h, g);
  if (problem.previous) ik::addPoseTerm(q, *problem.previous, temporalInformation_, h, g);
  const Eigen::LLT<ik::Normal> llt(h);
  if (llt.info() != Eigen::Success) return false;
  delta = llt.solve(g);
  return delta.allFinite();
}

IkResult StereoIkSolver::solve(const StereoIkProblem& p) {
  IkResult out;
  const HandModel& model = kinematics_.model();
  for (const StereoIkView& view : p.views) {
    for (const IkConstraint& c : view.constraints) {
      if (c.vertex < 0 || c.vertex >= kinematics_.vertexCount()) {
        out.pose = model.clampToLimits(p.prior);
        out.status = IkStatus::kBadVertex;
        return out;
      }
    }
  }
  HandPose q = model.clampToLimits(p.start ? *p.start : p.prior);
  Energy current = energy(q, p);
  out.initialCost = current.cost;
  out.initialRmsPx = current.used > 0 ? std::sqrt(current.squaredPx / current.used) : 0.0;
  for (int it = 0; it < config_.iterations; ++it) {
    PoseTangent delta;
    if (!step(q, p, delta)) {
      out.status = IkStatus::kSingular;
      break;
    }
    bool accepted = false;
    for (int half = 0; half <= config_.maxStepHalvings && !accepted; ++half) {
      const HandPose candidate = model.clampToLimits(applyTangent(q, delta));
      const Energy e = energy(candidate, p);
      if (e.cost <= current.cost) {
        q = candidate;
        current = e;
        accepted = true;
      }
      delta *= 0.5;
    }
    if (!accepted) break;
    ++out.iterations;
  }
  out.pose = q;
  out.constraintsUsed = current.used;
  out.finalCost = current.cost;
  out.finalRmsPx = current.used > 0 ? std::sqrt(current.squaredPx / current.used) : 0.0;
  return out;
}

}  // namespace chromocap
