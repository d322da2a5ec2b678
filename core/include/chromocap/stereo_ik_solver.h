// §4.3 inverse kinematics from two views (§8.2.1): the energy of ik_solver.h with the point
// constraints of both cameras,
//   q* = argmin sum_views sum_i w_i ||f_vi(q) - c_vi||^2_R + ||q - q_p||^2_Q + ||q - q_h||^2_P,
// where view 0 projects the forward-kinematics vertex through camera 1 (the pose's own frame)
// and view 1 first moves it into camera 2's frame (X_2 = R X_1 + t, stereo_rig.h) and projects
// it through camera 2's intrinsics and distortion. One camera fixes a vertex's ray only; two
// with a baseline fix its depth, so the wrist depth no longer rests on the crop size (§4.1).
//
// Unsynchronised cameras (§6.1.2): camera 2's frame is taken `offset` after camera 1's
// (FramePair::offsetNs). The caller passes `lag`, the tangent that carries the pose at camera
// 1's time to camera 2's (StereoTracker: offset / frame interval times the last frame-to-frame
// motion); view 1's vertices are posed at q (+) lag. The lag is a constant of the solve, so the
// Jacobian is that of the lagged pose times d(q (+) lag)/dq: the identity but for the rotation
// block, exp([lag_r]x), because q (+) e (+) lag = (q (+) lag) (+) (exp([lag_r]x) e) on rotations.
//
// Everything else (tangent space, joint-limit clamp, step halving, fixed iterations, status)
// is IkSolver's; solve() allocates nothing.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/ik_constraint.h"
#include "chromocap/ik_covariances.h"
#include "chromocap/ik_kinematics.h"
#include "chromocap/ik_solver.h"
#include "chromocap/profile.h"
#include "chromocap/status.h"

#include <array>
#include <optional>
#include <span>

namespace chromocap {

inline constexpr int kStereoViewCount = 2;

// Mesh vertices projected into either view, with their pixel Jacobians in the tangent space of
// the camera-1 pose q (ik_kinematics.h). Holds a pointer to the model, which must outlive it.
class TwoViewKinematics {
 public:
  TwoViewKinematics(const HandModel& model, const CameraIntrinsics& first, const StereoCamera& second);

  // View 0 at q, view 1 at q (+) lag. Allocation-free.
  void setPose(const HandPose& q, const PoseTangent& lag = PoseTangent::Zero());
  // Vertex v in view `view`'s camera frame (mm).
  Vec3d point(int view, int v) const;
  // d(pixel of vertex v in `view`)/d(tangent at q), distortion included; point(view, v).z()
  // must be > 0.
  PixelJacobian pixelJacobian(int view, int v) const;
  // The columns of pixelJacobian(view, v) that can be non-zero (the same in both views).
  VertexDofs vertexDofs(int v) const { return kinematics_[0].vertexDofs(v); }
  const CameraIntrinsics& camera(int view) const { return cameras_[static_cast<std::size_t>(view)]; }
  int vertexCount() const { return kinematics_[0].vertexCount(); }
  const HandModel& model() const { return kinematics_[0].model(); }

 private:
  std::array<IkKinematics, kStereoViewCount> kinematics_;
  std::array<CameraIntrinsics, kStereoViewCount> cameras_;
  Mat3d rotation_;       // camera 1 -> camera 2
  Vec3d translation_;
  Mat3d lagRotation_ = Mat3d::Identity();  // exp([lag_r]x)
};

struct StereoIkView {
  std::span<const IkConstraint> constraints;  // pixels of this view's camera
};

struct StereoIkProblem {
  HandPose prior = HandModel::neutralPose();  // q_p, camera 1 frame
  std::optional<HandPose> previous;           // q_h, camera 1 frame
  std::optional<HandPose> start;              // none: q_p
  std::array<StereoIkView, kStereoViewCount> views;
  PoseTangent lag = PoseTangent::Zero();      // view 1 sees q (+) lag
};

class StereoIkSolver {
 public:
  // The model must outlive the solver. Fails on a bad config, covariances or camera (named).
  static Result<StereoIkSolver> create(const HandModel& model, const CameraIntrinsics& first,
                                       const StereoCamera& second, const IkCovariances& covariances,
                                       const IkSolverConfig& config = {});

  // Allocation-free. IkResult's counts and pixel errors are over both views' constraints.
  IkResult solve(const StereoIkProblem& problem);

 private:
  StereoIkSolver(const HandModel& model, const CameraIntrinsics& first, const StereoCamera& second,
                 const IkCovariances& covariances, const IkSolverConfig& config);
  TwoViewKinematics kinematics_;
  IkSolverConfig config_;
  IkInformation information_;  // R^-1, Q^-1, P^-1
};

}  // namespace chromocap
