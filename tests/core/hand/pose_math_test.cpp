#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include <array>
#include <numbers>

namespace chromocap {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
// Tolerances are relative to about 1e-5: on armv7 NEON, Eigen divides and normalises with a
// reciprocal estimate plus Newton steps, a few ulp coarser than x86's IEEE division (seen here
// as 4e-6 relative under qemu-arm).

float angleBetween(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) {
  return a.angularDistance(b);
}

HandPose poseWith(const Vec3f& t, const Vec3f& r, float fingerValue) {
  HandPose q = HandPose::Constant(fingerValue);
  q.segment<3>(0) = t;
  q.segment<3>(3) = r;
  return q;
}

TEST(PoseMath, RotationRoundTrips) {
  for (const Vec3f& r : {Vec3f(0, 0, 0), Vec3f(1e-8f, -2e-8f, 0), Vec3f(0.3f, -0.2f, 0.1f),
                         Vec3f(0, 0, kPi - 1e-3f), Vec3f(-1.5f, 2.0f, 0.5f)}) {
    HandPose q = HandPose::Zero();
    q.segment<3>(3) = r;
    const Eigen::Quaternionf rot = poseRotation(q);
    EXPECT_NEAR(rot.norm(), 1.0f, 1e-5f);
    // The quaternion rotates by |r| about r.
    if (r.norm() > 1e-3f) {
      EXPECT_NEAR((rot * Vec3f::UnitX() - Eigen::AngleAxisf(r.norm(), r.normalized()) *
                                              Vec3f::UnitX()).norm(), 0.0f, 1e-5f);
    }
    HandPose back = HandPose::Zero();
    setPoseRotation(back, rot);
    EXPECT_NEAR(angleBetween(poseRotation(back), rot), 0.0f, 1e-3f);
    if (r.norm() < kPi - 1e-2f) {
      EXPECT_NEAR((back.segment<3>(3) - r).norm(), 0.0f, 1e-5f);
    }
  }
  // -q is the same rotation and is written with an angle <= pi.
  HandPose q = HandPose::Zero();
  setPoseRotation(q, Eigen::Quaternionf(-0.5f, -0.5f, -0.5f, -0.5f));
  EXPECT_NEAR(q.segment<3>(3).norm(), 2.0f * kPi / 3.0f, 1e-5f);
}

TEST(PoseMath, InterpolationHitsItsEndpointsAndSlerpsTheMiddle) {
  const HandPose a = poseWith(Vec3f(0, 10, 600), Vec3f(0, 0, 0.2f), 0.1f);
  const HandPose b = poseWith(Vec3f(100, -10, 700), Vec3f(0, 0, 1.4f), 0.9f);
  EXPECT_NEAR((interpolatePoses(a, b, 0.0f) - a).norm(), 0.0f, 1e-5f);
  EXPECT_NEAR((interpolatePoses(a, b, 1.0f) - b).norm(), 0.0f, 1e-4f);
  const HandPose mid = interpolatePoses(a, b, 0.5f);
  EXPECT_NEAR(mid[0], 50.0f, 1e-4f);
  EXPECT_NEAR(mid[dof::finger(2, 3)], 0.5f, 1e-6f);
  EXPECT_NEAR((mid.segment<3>(3) - Vec3f(0, 0, 0.8f)).norm(), 0.0f, 1e-5f);
  // Shortest arc: from +170 to -170 degrees about z goes through 180, not through 0.
  const HandPose c = poseWith(Vec3f::Zero(), Vec3f(0, 0, 170.0f * kPi / 180), 0);
  const HandPose d = poseWith(Vec3f::Zero(), Vec3f(0, 0, -170.0f * kPi / 180), 0);
  EXPECT_NEAR(poseRotation(interpolatePoses(c, d, 0.5f)).angularDistance(
                  Eigen::Quaternionf(Eigen::AngleAxisf(kPi, Vec3f::UnitZ()))), 0.0f, 1e-4f);
}

TEST(PoseMath, BlendWithOneHotWeightsReturnsThatPose) {
  const std::array<HandPose, 3> poses = {poseWith(Vec3f(1, 2, 3), Vec3f(0.1f, 0, 0), 0.1f),
                                         poseWith(Vec3f(4, 5, 6), Vec3f(0, 0.7f, 0), 0.4f),
                                         poseWith(Vec3f(7, 8, 9), Vec3f(0, 0, -1.2f), 0.8f)};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::array<float, 3> w{};
    w[i] = 2.5f;  // weights need not be normalised
    EXPECT_NEAR((blendPoses(poses, w) - poses[i]).norm(), 0.0f, 1e-4f) << i;
  }
}

TEST(PoseMath, BlendAveragesAndAlignsQuaternionSigns) {
  // Rotations of +179 and -179 degrees about z: their quaternions are nearly opposite in sign,
  // and their mean is the half turn, not the identity.
  const std::array<HandPose, 2> poses = {
      poseWith(Vec3f(0, 0, 500), Vec3f(0, 0, 179.0f * kPi / 180), 0.2f),
      poseWith(Vec3f(10, 0, 700), Vec3f(0, 0, -179.0f * kPi / 180), 0.6f)};
  const std::array<float, 2> w = {1.0f, 1.0f};
  const HandPose m = blendPoses(poses, w);
  EXPECT_NEAR(poseRotation(m).angularDistance(
                  Eigen::Quaternionf(Eigen::AngleAxisf(kPi, Vec3f::UnitZ()))), 0.0f, 1e-4f);
  EXPECT_NEAR(m[0], 5.0f, 1e-4f);
  EXPECT_NEAR(m[2], 600.0f, 1e-2f);
  EXPECT_NEAR(m[dof::finger(4, 0)], 0.4f, 1e-5f);
  // Unequal weights pull toward the heavier pose, as interpolation does.
  const std::array<float, 2> w2 = {3.0f, 1.0f};
  const HandPose b = blendPoses(poses, w2);
  const HandPose s = interpolatePoses(poses[0], poses[1], 0.25f);
  EXPECT_NEAR((b.head<3>() - s.head<3>()).norm(), 0.0f, 1e-2f);
  EXPECT_NEAR((b.tail<kDofCount - 6>() - s.tail<kDofCount - 6>()).norm(), 0.0f, 1e-4f);
  EXPECT_NEAR(poseRotation(b).angularDistance(poseRotation(s)), 0.0f, 1e-3f);
}

}  // namespace
}  // namespace chromocap
