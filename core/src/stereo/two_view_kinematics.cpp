// §8.2.1: mesh vertices and their pixel Jacobians in either camera of the rig
// (stereo_ik_solver.h).
#include "chromocap/stereo_ik_solver.h"

#include <Eigen/Geometry>

namespace chromocap {

TwoViewKinematics::TwoViewKinematics(const HandModel& model, const CameraIntrinsics& first,
                                     const StereoCamera& second)
    : kinematics_{IkKinematics(model), IkKinematics(model)},
      cameras_{first, second.camera},
      rotation_(second.rotation),
      translation_(second.translation) {}

void TwoViewKinematics::setPose(const HandPose& q, const PoseTangent& lag) {
  kinematics_[0].setPose(q);
  kinematics_[1].setPose(applyTangent(q, lag));
  const Vec3d r = lag.segment<3>(dof::kRx);
  const double angle = r.norm();
  lagRotation_ = angle < 1e-12 ? Mat3d::Identity() : Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

Vec3d TwoViewKinematics::point(int view, int v) const {
  const Vec3d p = kinematics_[static_cast<std::size_t>(view)].vertex(v);
  return view == 0 ? p : Vec3d(rotation_ * p + translation_);
}

PixelJacobian TwoViewKinematics::pixelJacobian(int view, int v) const {
  const auto k = static_cast<std::size_t>(view);
  if (view == 0) return projectionJacobian(cameras_[0], point(0, v)) * kinematics_[0].vertexJacobian(v);
  // d(R p' + t)/d e' = R J', and e' = M e with M = I but exp([lag_r]x) on the rotation block.
  VertexJacobian j = rotation_ * kinematics_[k].vertexJacobian(v);
  j.middleCols<3>(dof::kRx) = j.middleCols<3>(dof::kRx) * lagRotation_;
  return projectionJacobian(cameras_[k], point(view, v)) * j;
}

}  // namespace chromocap
