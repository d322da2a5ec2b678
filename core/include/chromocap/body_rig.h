// The two-camera rig of §6.1.2 (two 640x480 webcams about two metres apart) as the body
// tracker sees it: each camera's intrinsics and its pose in the stage frame. The stage frame
// is camera-like (x right, y down, z forward) so the body pose's conventions (body_model.h)
// hold in it unchanged.
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/camera.h"

#include <Eigen/Geometry>

#include <array>

namespace chromocap {

inline constexpr int kBodyViews = 2;

struct StereoRig {
  std::array<CameraIntrinsics, kBodyViews> cameras{};
  // Stage point -> camera point (p_c = stageToCamera * p_s), rigid.
  std::array<Eigen::Isometry3f, kBodyViews> stageToCamera{Eigen::Isometry3f::Identity(),
                                                          Eigen::Isometry3f::Identity()};
};

// The same body pose expressed in another frame: root position and rotation moved by `t`
// (articulation unchanged).
inline BodyPose transformBodyPose(const BodyPose& q, const Eigen::Isometry3f& t) {
  BodyPose out = q;
  const Eigen::AngleAxisf root(q.segment<3>(3).norm(),
                               q.segment<3>(3).norm() > 0 ? Vec3f(q.segment<3>(3).normalized())
                                                          : Vec3f::UnitX());
  out.head<3>() = t * Vec3f(q.head<3>());
  const Eigen::AngleAxisf moved(Eigen::Quaternionf(t.linear() * root.toRotationMatrix()));
  out.segment<3>(3) = moved.axis() * moved.angle();
  return out;
}

}  // namespace chromocap
