// §4.1.4 / §4.3: the prior's per-frame covariance from its neighbours (ik_prior_spread.h).
#include "chromocap/ik_prior_spread.h"

#include "chromocap/ik_kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace chromocap {

namespace {

Mat3d rotationOf(const HandPose& q) {
  const Vec3d r = q.segment<3>(dof::kRx).cast<double>();
  const double a = r.norm();
  return a > 0.0 ? Eigen::AngleAxisd(a, r / a).toRotationMatrix() : Mat3d::Identity();
}

}  // namespace

PoseCovariance neighbourSpread(std::span<const HandPose> poses, std::span<const float> weights,
                               const HandPose& blend, const HandPose& placed) {
  PoseCovariance s = PoseCovariance::Zero();
  const std::size_t n = std::min(poses.size(), weights.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += static_cast<double>(weights[i]);
  if (!(sum > 0.0)) return s;
  for (std::size_t i = 0; i < n; ++i) {
    PoseTangent e = poseDifference(poses[i], blend);
    e.head<3>().setZero();
    s.noalias() += (static_cast<double>(weights[i]) / sum) * e * e.transpose();
  }
  // log(P R_i R_b^T P^T) = P log(R_i R_b^T) for the placement P = R_placed R_b^T.
  const Mat3d p = rotationOf(placed) * rotationOf(blend).transpose();
  s.middleRows<3>(dof::kRx) = p * s.middleRows<3>(dof::kRx);
  s.middleCols<3>(dof::kRx) = s.middleCols<3>(dof::kRx) * p.transpose();
  return s;
}

PoseCovariance priorInformation(const PoseCovariance& base, const PoseCovariance& spread, double gain) {
  const PoseCovariance c = base + gain * spread;
  PoseCovariance info = c.llt().solve(PoseCovariance::Identity());
  return 0.5 * (info + info.transpose());
}

}  // namespace chromocap
