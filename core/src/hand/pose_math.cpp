#include "chromocap/pose_math.h"

#include <cassert>
#include <cmath>

namespace chromocap {
namespace {
constexpr float kSmallAngle = 1e-6f;
}

Eigen::Quaternionf poseRotation(const HandPose& q) {
  const Vec3f r = q.segment<3>(dof::kRx);
  const float angle = r.norm();
  if (angle < kSmallAngle) {
    // First order: q = (1, r/2), exact to rounding at such angles.
    return Eigen::Quaternionf(1.0f, 0.5f * r.x(), 0.5f * r.y(), 0.5f * r.z()).normalized();
  }
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, r / angle));
}

void setPoseRotation(HandPose& q, const Eigen::Quaternionf& r) {
  Eigen::Quaternionf u = r.normalized();
  if (u.w() < 0.0f) u.coeffs() = -u.coeffs();
  const Vec3f v = u.vec();
  const float s = v.norm();
  if (s < kSmallAngle) {
    q.segment<3>(dof::kRx) = 2.0f * v;
    return;
  }
  const float angle = 2.0f * std::atan2(s, u.w());
  q.segment<3>(dof::kRx) = v * (angle / s);
}

HandPose interpolatePoses(const HandPose& a, const HandPose& b, float t) {
  HandPose out = a + t * (b - a);
  setPoseRotation(out, poseRotation(a).slerp(t, poseRotation(b)));
  return out;
}

HandPose blendPoses(std::span<const HandPose> poses, std::span<const float> weights) {
  assert(!poses.empty() && poses.size() == weights.size());
  float total = 0.0f;
  HandPose out = HandPose::Zero();
  const Eigen::Quaternionf first = poseRotation(poses[0]);
  Eigen::Vector4f sum = Eigen::Vector4f::Zero();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    assert(weights[i] >= 0.0f);
    total += weights[i];
    out += weights[i] * poses[i];
    Eigen::Vector4f c = poseRotation(poses[i]).coeffs();
    if (c.dot(first.coeffs()) < 0.0f) c = -c;
    sum += weights[i] * c;
  }
  assert(total > 0.0f);
  out /= total;
  const float norm = sum.norm();
  setPoseRotation(out, norm > 0.0f ? Eigen::Quaternionf(sum / norm) : first);
  return out;
}

}  // namespace chromocap
