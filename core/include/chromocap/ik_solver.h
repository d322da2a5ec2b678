// §4.3 / §4.3.1 pose refinement by inverse kinematics: Gauss-Newton on
//   q* = argmin sum_i w_i ||f_i(q) - c_i||^2_R + ||q - q_p||^2_Q + ||q - q_h||^2_P
// where f_i projects constraint i's mesh vertex (CameraIntrinsics::project, distortion
// included), q_p is the blended prior of Eq. 4.1 placed in the camera, and q_h the previous
// frame's final pose (none on the first frame after a loss: the term is then dropped).
//
// Each iteration solves the thesis' update
//   dq = (J^T W J + A_p^T Q^-1 A_p + A_h^T P^-1 A_h)^-1 (J^T W dc - A_p^T Q^-1 e_p - A_h^T P^-1 e_h)
// in the tangent space of ik_kinematics.h (W = w_i R^-1 per constraint, e = q (-) q_p or q_h,
// A = d e / d dq: identity except the inverse left Jacobian of SO(3) on the rotation block).
// With A = I and e = -(q_p - q) it is exactly §4.3's formula; the tangent space only keeps the
// rotation terms continuous across the rotation-vector wrap at pi.
//
// Joint limits: finger angles are projected onto HandModel's limits after every step (a
// clamp, not a barrier; the global DOFs are unbounded). Step control: a step that raises the
// energy is halved up to `maxStepHalvings` times; if none lowers it the solver stops there.
// With no constraints the gradient at q_p is zero (and the temporal term only pulls toward
// q_h), so too few constraints leave the pose at the prior: the prior term alone does that.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/ik_constraint.h"
#include "chromocap/ik_covariances.h"
#include "chromocap/ik_kinematics.h"
#include "chromocap/status.h"

#include <optional>
#include <span>

namespace chromocap {

struct IkSolverConfig {
  int iterations = 5;        // Gauss-Newton iterations, fixed (1..100)
  int maxStepHalvings = 3;   // 0..20
  Status validate() const;   // names the offending field
};

struct IkProblem {
  HandPose prior = HandModel::neutralPose();    // q_p
  std::optional<HandPose> previous;             // q_h
  std::optional<HandPose> start;                // where Gauss-Newton starts; none: at q_p
  std::span<const IkConstraint> constraints;    // any number (CorrespondenceBuilder: <= kMaxIkConstraints)
  // Q^-1 for this problem (e.g. ik_prior_spread.h: widened where the blended neighbours
  // disagree); none: the solver's, from its IkCovariances. Must outlive solve().
  const PoseCovariance* priorInformation = nullptr;
};

enum class IkStatus {
  kOk,
  kBadVertex,   // a constraint's vertex index is outside the mesh: nothing was solved
  kSingular,    // the normal equations were not positive definite (a covariance problem)
};
const char* toString(IkStatus status);

struct IkResult {
  HandPose pose = HandModel::neutralPose();  // q*, finger angles within the joint limits
  IkStatus status = IkStatus::kOk;
  int iterations = 0;        // steps taken (a stop on no improvement ends early)
  int constraintsUsed = 0;   // constraints in front of the camera at the final pose
  double initialCost = 0.0;  // the energy at the start
  double finalCost = 0.0;    // the energy at q*
  double initialRmsPx = 0.0; // root mean square reprojection error of the constraints at the start
  double finalRmsPx = 0.0;   // ... at q*
};

class IkSolver {
 public:
  // The model must outlive the solver. Fails on a bad config or covariances (named).
  static Result<IkSolver> create(const HandModel& model, const CameraIntrinsics& camera,
                                 const IkCovariances& covariances,
                                 const IkSolverConfig& config = {});

  // Allocation-free.
  IkResult solve(const IkProblem& problem);

  const IkSolverConfig& config() const { return config_; }

 private:
  IkSolver(const HandModel& model, const CameraIntrinsics& camera,
           const IkCovariances& covariances, const IkSolverConfig& config);
  IkKinematics kinematics_;
  CameraIntrinsics camera_;
  IkSolverConfig config_;
  IkInformation information_;  // R^-1, Q^-1, P^-1
};

}  // namespace chromocap
