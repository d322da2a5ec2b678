// temporal_blend.h: the Eq. 4.1 weights times each neighbour's likelihood under the previous
// frame's pose (§4.3.1 before the blend): exact factors on rotation and fingers, translation
// ignored, the marginal (P + Q)⁻¹, no zero sum, no allocation.
#include "chromocap/temporal_blend.h"

#include "chromocap/lookup.h"
#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <array>
#include <cmath>
#include <numbers>

namespace chromocap {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

HandPose turned(const HandPose& q, float degrees, const Vec3f& axis) {
  HandPose out = q;
  setPoseRotation(out, Eigen::Quaternionf(Eigen::AngleAxisf(degrees * kDeg, axis.normalized())) * poseRotation(q));
  return out;
}

// Near the neutral rotation of pi about z, where the rotation vector wraps.
HandPose reference() {
  HandPose q = HandPose::Zero();
  setPoseRotation(q, Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float> - 0.01f, Vec3f::UnitZ())));
  for (int k = dof::kFirstFinger; k < kDofCount; ++k) q[k] = 0.02f * static_cast<float>(k);
  q[dof::kTz] = 450.0f;
  return q;
}

TEST(TemporalBlend, InformationIsTheInverseOfTheMarginalNotABlockOfTheInverse) {
  IkCovariances c = defaultIkCovariances();
  // Wrist depth correlated with the rotation about x: the full inverse's block differs from
  // the marginal's inverse.
  c.prior(dof::kTz, dof::kRx) = c.prior(dof::kRx, dof::kTz) = 0.8 * std::sqrt(c.prior(dof::kTz, dof::kTz) * c.prior(dof::kRx, dof::kRx));
  const TemporalBlendInformation info = temporalBlendInformation(c);
  const PoseCovariance sum = c.prior + c.temporal;
  const TemporalBlendInformation marginal = sum.bottomRightCorner<kTemporalBlendDofs, kTemporalBlendDofs>();
  EXPECT_LT((info * marginal - TemporalBlendInformation::Identity()).norm(), 1e-9);
  const PoseCovariance fullInverse = sum.inverse();
  EXPECT_GT((info - fullInverse.bottomRightCorner<kTemporalBlendDofs, kTemporalBlendDofs>()).norm(), 1.0);
}

TEST(TemporalBlend, AWrongRotationLosesExactlyItsLikelihoodUnderPPlusQ) {
  const IkCovariances c = defaultIkCovariances();
  const TemporalBlendInformation info = temporalBlendInformation(c);
  const HandPose previous = reference();
  // Equal Eq. 4.1 weights; neighbour 0 agrees with q_h, neighbour 1 is turned 30° about y,
  // neighbour 2 has one finger angle 0.3 rad off and another translation (ignored).
  std::array<HandPose, 3> placed = {previous, turned(previous, 30.0f, Vec3f::UnitY()), previous};
  placed[2][dof::finger(2, 1)] += 0.3f;
  placed[2][dof::kTx] += 80.0f;
  std::array<float, 3> w = {1.f / 3, 1.f / 3, 1.f / 3};
  reweightByPrevious(placed, previous, info, 1.0, w);
  const double rotVar = c.prior(dof::kRy, dof::kRy) + c.temporal(dof::kRy, dof::kRy);
  const double fingerVar = c.prior(dof::finger(2, 1), dof::finger(2, 1)) + c.temporal(dof::finger(2, 1), dof::finger(2, 1));
  const double a = 30.0 * std::numbers::pi / 180.0;
  const double f1 = std::exp(-0.5 * a * a / rotVar), f2 = std::exp(-0.5 * 0.09 / fingerVar);
  const double sum = 1.0 + f1 + f2;
  EXPECT_NEAR(w[0], 1.0 / sum, 1e-5);
  EXPECT_NEAR(w[1], f1 / sum, 1e-5);
  EXPECT_NEAR(w[2], f2 / sum, 1e-5);
  EXPECT_LT(w[1], 0.05f * w[0]);  // 30° against (P + Q)'s 10°: the flipped neighbour is out
  EXPECT_NEAR(w[0] + w[1] + w[2], 1.0f, 1e-6f);
}

TEST(TemporalBlend, GainTempersTheFactorAndZeroLeavesEquation41) {
  const TemporalBlendInformation info = temporalBlendInformation(defaultIkCovariances());
  const HandPose previous = reference();
  const std::array<HandPose, 2> placed = {previous, turned(previous, 20.0f, Vec3f::UnitX())};
  std::array<float, 2> full = {0.6f, 0.4f}, half = full, off = full;
  reweightByPrevious(placed, previous, info, 1.0, full);
  reweightByPrevious(placed, previous, info, 0.5, half);
  reweightByPrevious(placed, previous, info, 0.0, off);
  // The log-factor scales with the gain: (w1/w0) / (0.4/0.6) is f at gain 1 and sqrt(f) at 0.5.
  const double f = (full[1] / full[0]) / (0.4 / 0.6);
  EXPECT_NEAR((half[1] / half[0]) / (0.4 / 0.6), std::sqrt(f), 1e-4);
  EXPECT_LT(f, 0.5);
  EXPECT_FLOAT_EQ(off[0], 0.6f);
  EXPECT_FLOAT_EQ(off[1], 0.4f);
}

TEST(TemporalBlend, TheRotationIsComparedAcrossTheWrap) {
  // q_h just below pi about z, the neighbour just above (its rotation vector flips sign): they
  // are 2° apart, not ~360°, and keep nearly their weight.
  const TemporalBlendInformation info = temporalBlendInformation(defaultIkCovariances());
  const HandPose previous = reference();
  const std::array<HandPose, 2> placed = {previous, turned(previous, 2.0f, Vec3f::UnitZ())};
  ASSERT_LT(placed[1][dof::kRz] * previous[dof::kRz], 0.0f);  // the vector wrapped
  std::array<float, 2> w = {0.5f, 0.5f};
  reweightByPrevious(placed, previous, info, 1.0, w);
  EXPECT_GT(w[1], 0.48f);
}

TEST(TemporalBlend, NoZeroSumFromTinyWeightsOrHugeDistances) {
  const TemporalBlendInformation info = temporalBlendInformation(defaultIkCovariances());
  const HandPose previous = reference();
  std::array<HandPose, 3> placed = {turned(previous, 170.0f, Vec3f::UnitX()), turned(previous, 160.0f, Vec3f::UnitY()), previous};
  for (int k = dof::kFirstFinger; k < kDofCount; ++k) placed[0][k] += 2.0f, placed[1][k] -= 2.0f;
  std::array<float, 3> w = {0.999f, 1e-3f, 0.0f};  // the one that agrees has weight 0: stays 0
  reweightByPrevious(placed, previous, info, 1.0, w);
  for (const float x : w) EXPECT_TRUE(std::isfinite(x));
  EXPECT_NEAR(w[0] + w[1], 1.0f, 1e-6f);
  EXPECT_EQ(w[2], 0.0f);
  std::array<float, 2> zero = {0.0f, 0.0f};
  reweightByPrevious(std::span<const HandPose>(placed).first(2), previous, info, 1.0, zero);
  EXPECT_EQ(zero[0], 0.0f);
  EXPECT_EQ(zero[1], 0.0f);
}

TEST(TemporalBlend, AllocatesNothing) {
  const TemporalBlendInformation info = temporalBlendInformation(defaultIkCovariances());
  const HandPose previous = reference();
  std::array<HandPose, kMaxNeighbours> placed;
  std::array<float, kMaxNeighbours> w{};
  for (std::size_t i = 0; i < placed.size(); ++i) {
    placed[i] = turned(previous, static_cast<float>(i), Vec3f(1.0f, 0.5f, 0.2f));
    w[i] = 1.0f / static_cast<float>(kMaxNeighbours);
  }
  const long before = testing::allocationCount();
  reweightByPrevious(placed, previous, info, 1.0, w);
  EXPECT_EQ(testing::allocationCount() - before, 0);
  EXPECT_GT(w[0], w[kMaxNeighbours - 1]);
}

}  // namespace
}  // namespace chromocap
