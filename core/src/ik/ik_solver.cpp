// §4.3 / §4.3.1: Gauss-Newton pose refinement (see ik_solver.h for the update and its choices).
#include "chromocap/ik_solver.h"

#include "chromocap/rasterizer.h"
#include "ik/ik_pose_term.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <string>

namespace chromocap {

using ik::addPoseTerm;
using ik::Normal;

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
    : kinematics_(model), camera_(camera), config_(config) {
  constraintInformation_ = covariances.constraint.inverse();
  priorInformation_ = covariances.prior.llt().solve(PoseCovariance::Identity());
  temporalInformation_ = covariances.temporal.llt().solve(PoseCovariance::Identity());
  // Symmetrise: the inverse of a symmetric matrix is symmetric only to rounding.
  priorInformation_ = 0.5 * (priorInformation_ + priorInformation_.transpose()).eval();
  temporalInformation_ = 0.5 * (temporalInformation_ + temporalInformation_.transpose()).eval();
}

IkSolver::Energy IkSolver::energy(const HandPose& q, const IkProblem& problem) {
  kinematics_.setPose(q);
  Energy e;
  for (const IkConstraint& c : problem.constraints) {
    const Vec3d p = kinematics_.vertex(c.vertex);
    if (p.z() < kNearPlaneMm) continue;  // behind the camera: no projection, no constraint
    const Vec2d r = c.target().cast<double>() - camera_.project(p);
    e.cost += c.weight * r.dot(constraintInformation_ * r);
    e.squaredPx += r.squaredNorm();
    ++e.used;
  }
  const PoseTangent ep = poseDifference(q, problem.prior);
  e.cost += ep.dot(priorInformation(problem) * ep);
  if (problem.previous) {
    const PoseTangent eh = poseDifference(q, *problem.previous);
    e.cost += eh.dot(temporalInformation_ * eh);
  }
  return e;
}

bool IkSolver::step(const HandPose& q, const IkProblem& problem, PoseTangent& delta) {
  kinematics_.setPose(q);
  Normal h = Normal::Zero();
  PoseTangent g = PoseTangent::Zero();
  for (const IkConstraint& c : problem.constraints) {
    const Vec3d p = kinematics_.vertex(c.vertex);
    if (p.z() < kNearPlaneMm) continue;
    const PixelJacobian j = projectionJacobian(camera_, p) * kinematics_.vertexJacobian(c.vertex);
    const Vec2d r = c.target().cast<double>() - camera_.project(p);
    const Eigen::Matrix<double, kDofCount, 2> jw =
        j.transpose() * (static_cast<double>(c.weight) * constraintInformation_);
    h.noalias() += jw * j;
    g.noalias() += jw * r;
  }
  addPoseTerm(q, problem.prior, priorInformation(problem), h, g);
  if (problem.previous) addPoseTerm(q, *problem.previous, temporalInformation_, h, g);
  const Eigen::LLT<Normal> llt(h);
  if (llt.info() != Eigen::Success) return false;
  delta = llt.solve(g);
  return delta.allFinite();
}

IkResult IkSolver::solve(const IkProblem& problem) {
  IkResult out;
  const HandModel& model = kinematics_.model();
  const IkProblem& p = problem;
  for (const IkConstraint& c : p.constraints) {
    if (c.vertex < 0 || c.vertex >= kinematics_.vertexCount()) {
      out.pose = model.clampToLimits(p.prior);
      out.status = IkStatus::kBadVertex;
      return out;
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
    if (!accepted) break;  // no step lowers the energy: at a minimum to our precision
    ++out.iterations;
  }
  out.pose = q;
  out.constraintsUsed = current.used;
  out.finalCost = current.cost;
  out.finalRmsPx = current.used > 0 ? std::sqrt(current.squaredPx / current.used) : 0.0;
  return out;
}

}  // namespace chromocap
