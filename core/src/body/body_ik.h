// §6.3 two-camera pose refinement of the upper body: Gauss-Newton on
//   q* = argmin sum_i ||pi_v(i)(T_v x_i(q)) - c_i||^2 / s_px^2 + ||q (-) q_p||^2_Q + ||q (-) q_h||^2_P
// with constraints from both views (T_v the stage-to-camera transform of view v, x_i a mesh
// vertex on its bone), the pose prior q_p (the views' blended lookups, Eq. 4.1; dropped when
// the prior is off) and the previous frame q_h (§4.3.1). Q and P are diagonal (position,
// rotation, articulation sigmas). The update is in the tangent space: position added, the
// root rotation composed on the right (body frame), angles added and clamped to the limits.
// The Jacobian is by forward differences (19 columns, a few dozen constraint vertices: cheaper
// than deriving the tree's analytic one, and checked against the energy by the step control).
// Fixed-size storage; solve() allocates nothing.
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/body_rig.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>

namespace chromocap::body {

inline constexpr int kBodyIkDofs = body_dof::kUsed;   // 19: 6 global + 13 articulation
inline constexpr int kMaxBodyConstraints = kBodyViews * kPatchCount;

struct BodyConstraint {
  std::uint8_t view = 0;
  std::uint32_t vertex = 0;  // into BodyModel::localVertices()
  Vec2f target = Vec2f::Zero();
};

struct BodyIkWeights {
  float constraintSigmaPx = 3.0f;
  float priorPositionMm = 250.0f, priorRotationRad = 0.25f, priorAngleRad = 0.30f;
  float temporalPositionMm = 120.0f, temporalRotationRad = 0.35f, temporalAngleRad = 0.5f;
};

struct BodyIkProblem {
  BodyPose start = BodyPose::Zero();
  std::optional<BodyPose> prior;
  std::optional<BodyPose> previous;
  const BodyConstraint* constraints = nullptr;
  int constraintCount = 0;
  // Unsynchronised views (§6.1.2): view v saw the body viewLead[v] frame periods after the
  // frame's time, so its constraints are on q extrapolated from the previous frame,
  // q + viewLead[v] (q - q_h) (translation and articulation; the root rotation is not
  // extrapolated). Needs `previous`; zero when the cameras are synchronised.
  std::array<float, kBodyViews> viewLead{};
};

struct BodyIkResult {
  BodyPose pose = BodyPose::Zero();
  int iterations = 0;
  double initialRmsPx = 0, finalRmsPx = 0;
  double finalCost = 0;  // the energy at pose (all terms)
};

class BodyIk {
 public:
  BodyIk(const BodyModel& model, const StereoRig& rig, const BodyIkWeights& weights, int iterations);
  BodyIkResult solve(const BodyIkProblem& problem);

 private:
  static constexpr int kMaxRows = 2 * kMaxBodyConstraints + 2 * kBodyIkDofs;
  using Residual = Eigen::Matrix<double, kMaxRows, 1>;
  int residuals(const BodyPose& q, const BodyIkProblem& p, Residual& r, double& squaredPx) const;
  void viewBones(const BodyPose& q, const BodyIkProblem& p,
                 std::array<std::array<Eigen::Isometry3f, kBodyBoneCount>, kBodyViews>& bones) const;
  BodyPose retract(const BodyPose& q, const Eigen::Matrix<double, kBodyIkDofs, 1>& d) const;

  const BodyModel& model_;
  StereoRig rig_;
  BodyIkWeights weights_;
  int iterations_;
  Residual r0_, r1_;
  Eigen::Matrix<double, kMaxRows, kBodyIkDofs> jacobian_;
};

}  // namespace chromocap::body
