// The pose terms of the §4.3 energy, ||q (-) ref||^2_info (the prior Q and the temporal P), as
// the Gauss-Newton normal equations take them; shared by IkSolver and StereoIkSolver.
#pragma once

#include "chromocap/ik_covariances.h"
#include "chromocap/ik_kinematics.h"

namespace chromocap::ik {

using Normal = Eigen::Matrix<double, kDofCount, kDofCount>;

// Adds the pose term with information `info` to h and g. Its Jacobian A = d e / d dq is the
// identity but for the 3x3 rotation block B (the inverse left Jacobian of SO(3)), so A^T info A
// and A^T info e are formed from that block alone.
inline void addPoseTerm(const HandPose& q, const HandPose& ref, const PoseCovariance& info,
                        Normal& h, PoseTangent& g) {
  const PoseTangent e = poseDifference(q, ref);
  const Eigen::Matrix3d b = rotationDifferenceJacobian(e.segment<3>(dof::kRx));
  Normal m = info;
  m.middleRows<3>(dof::kRx) = b.transpose() * info.middleRows<3>(dof::kRx);  // A^T info
  PoseTangent ge = m * e;                                                      // A^T info e
  m.middleCols<3>(dof::kRx) = m.middleCols<3>(dof::kRx) * b;                 // A^T info A
  h += m;
  g -= ge;
}

// ||q (-) ref||^2_info.
inline double poseTermCost(const HandPose& q, const HandPose& ref, const PoseCovariance& info) {
  const PoseTangent e = poseDifference(q, ref);
  return e.dot(info * e);
}

}  // namespace chromocap::ik
