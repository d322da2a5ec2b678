#include "body/body_ik.h"

#include "chromocap/pose_math.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>

namespace chromocap::body {
namespace {

// Rotation error of q relative to r, in r's body frame (log map, angle <= pi).
Vec3f rotationError(const BodyPose& q, const BodyPose& r) {
  const Eigen::AngleAxisf e(poseRotation(r).conjugate() * poseRotation(q));
  return e.axis() * e.angle();
}

}  // namespace

BodyIk::BodyIk(const BodyModel& model, const StereoRig& rig, const BodyIkWeights& weights, int iterations)
    : model_(model), rig_(rig), weights_(weights), iterations_(iterations) {}

void BodyIk::viewBones(const BodyPose& q, const BodyIkProblem& p,
                       std::array<std::array<Eigen::Isometry3f, kBodyBoneCount>, kBodyViews>& bones) const {
  model_.boneTransforms(q, bones[0]);
  for (int v = 0; v < kBodyViews; ++v) {
    const auto k = static_cast<std::size_t>(v);
    const float lead = p.previous ? p.viewLead[k] : 0.0f;
    if (lead == 0.0f) {
      if (v > 0) bones[k] = bones[0];
      continue;
    }
    BodyPose ahead = q;
    ahead.head<3>() += lead * (q.head<3>() - p.previous->head<3>());
    ahead.segment<kBodyIkDofs - 6>(6) += lead * (q.segment<kBodyIkDofs - 6>(6) - p.previous->segment<kBodyIkDofs - 6>(6));
    model_.boneTransforms(model_.clampToLimits(ahead), bones[k]);
  }
}

int BodyIk::residuals(const BodyPose& q, const BodyIkProblem& p, Residual& r, double& squaredPx) const {
  std::array<std::array<Eigen::Isometry3f, kBodyBoneCount>, kBodyViews> bones;
  viewBones(q, p, bones);
  const auto& local = model_.localVertices();
  const auto& boneOf = model_.mesh().vertexBone;
  int n = 0;
  squaredPx = 0;
  const double inv = 1.0 / weights_.constraintSigmaPx;
  for (int i = 0; i < p.constraintCount; ++i) {
    const BodyConstraint& c = p.constraints[i];
    const Vec3f stage = bones[c.view][boneOf[c.vertex]] * local[c.vertex];
    const Vec3f cam = rig_.stageToCamera[c.view] * stage;
    Vec2d e = Vec2d::Zero();
    if (cam.z() > 100.0f) e = rig_.cameras[c.view].project(cam.cast<double>()) - c.target.cast<double>();
    squaredPx += e.squaredNorm();
    r[n++] = e.x() * inv;
    r[n++] = e.y() * inv;
  }
  const auto term = [&](const BodyPose& ref, float pos, float rot, float ang) {
    for (int k = 0; k < 3; ++k) r[n++] = (q[k] - ref[k]) / pos;
    const Vec3f re = rotationError(q, ref);
    for (int k = 0; k < 3; ++k) r[n++] = re[k] / rot;
    for (int k = 6; k < kBodyIkDofs; ++k) r[n++] = (q[k] - ref[k]) / ang;
  };
  if (p.prior) term(*p.prior, weights_.priorPositionMm, weights_.priorRotationRad, weights_.priorAngleRad);
  if (p.previous)
    term(*p.previous, weights_.temporalPositionMm, weights_.temporalRotationRad, weights_.temporalAngleRad);
  return n;
}

BodyPose BodyIk::retract(const BodyPose& q, const Eigen::Matrix<double, kBodyIkDofs, 1>& d) const {
  BodyPose out = q;
  for (int k = 0; k < 3; ++k) out[k] += static_cast<float>(d[k]);
  const Vec3f w = d.segment<3>(3).cast<float>();
  const float angle = w.norm();
  if (angle > 0.0f) {
    const Eigen::Quaternionf step(Eigen::AngleAxisf(angle, w / angle));
    setPoseRotation(out, (poseRotation(q) * step).normalized());
  }
  for (int k = 6; k < kBodyIkDofs; ++k) out[k] += static_cast<float>(d[k]);
  return model_.clampToLimits(out);
}

BodyIkResult BodyIk::solve(const BodyIkProblem& problem) {
  BodyIkResult result;
  BodyPose q = model_.clampToLimits(problem.start);
  double px = 0;
  int rows = residuals(q, problem, r0_, px);
  double cost = r0_.head(rows).squaredNorm();
  const int constraintCount = std::max(1, problem.constraintCount);
  result.initialRmsPx = std::sqrt(px / constraintCount);
  using Step = Eigen::Matrix<double, kBodyIkDofs, 1>;
  for (int it = 0; it < iterations_ && rows > 0; ++it) {
    // Forward differences: 0.5 mm, 1 mrad.
    for (int k = 0; k < kBodyIkDofs; ++k) {
      Step d = Step::Zero();
      const double h = k < 3 ? 0.5 : 1e-3;
      d[k] = h;
      double unused = 0;
      residuals(retract(q, d), problem, r1_, unused);
      jacobian_.col(k).head(rows) = (r1_.head(rows) - r0_.head(rows)) / h;
    }
    const auto j = jacobian_.topRows(rows);
    Eigen::Matrix<double, kBodyIkDofs, kBodyIkDofs> h = j.transpose() * j;
    h.diagonal().array() += 1e-6 + 1e-3 * h.diagonal().array();
    const Step g = j.transpose() * r0_.head(rows);
    Step delta = -Eigen::LDLT<Eigen::Matrix<double, kBodyIkDofs, kBodyIkDofs>>(h).solve(g);
    bool improved = false;
    for (int halving = 0; halving < 4 && !improved; ++halving, delta *= 0.5) {
      const BodyPose trial = retract(q, delta);
      double trialPx = 0;
      const int trialRows = residuals(trial, problem, r1_, trialPx);
      const double trialCost = r1_.head(trialRows).squaredNorm();
      if (trialCost < cost) {
        q = trial, cost = trialCost, px = trialPx, r0_ = r1_, rows = trialRows;
        improved = true;
      }
    }
    ++result.iterations;
    if (!improved) break;
  }
  result.pose = q;
  result.finalRmsPx = std::sqrt(px / constraintCount);
  result.finalCost = cost;
  return result;
}

}  // namespace chromocap::body
