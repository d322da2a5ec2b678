// The right hand is the left hand's mirror image (hand_model.h, Sides): same finger angles,
// hand-frame x negated, every DOF keeping its meaning.
#include "chromocap/hand_model.h"

#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include <random>

namespace chromocap {
namespace {

HandPose randomFingers(const HandModel& m, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  HandPose q = HandPose::Zero();
  for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    q[i] = m.lowerLimits()[k] + u(rng) * (m.upperLimits()[k] - m.lowerLimits()[k]);
  }
  return q;
}

const Vec3f kMirror(-1.0f, 1.0f, 1.0f);

TEST(HandSide, TheRightHandsJointsAreTheLeftHandsMirroredForEveryPose) {
  const HandModel left = HandModel::create(190.0f, HandSide::kLeft);
  const HandModel right = HandModel::create(190.0f, HandSide::kRight);
  EXPECT_EQ(left.side(), HandSide::kLeft);
  EXPECT_EQ(right.side(), HandSide::kRight);
  std::mt19937 rng(5);
  for (int n = 0; n < 200; ++n) {
    const HandPose q = randomFingers(left, rng);  // identity global pose: hand frame = camera
    Joints3 l, r;
    left.forwardKinematics(q, l);
    right.forwardKinematics(q, r);
    for (int j = 0; j < kJointCount; ++j)
      EXPECT_LT((r[static_cast<std::size_t>(j)] - l[static_cast<std::size_t>(j)].cwiseProduct(kMirror)).norm(), 1e-3f)
          << "pose " << n << " joint " << j;
  }
}

TEST(HandSide, TheThumbIsOnTheOtherSideAndFlexionStillCurlsTowardThePalm) {
  const HandModel left = HandModel::create(190.0f, HandSide::kLeft);
  const HandModel right = HandModel::create(190.0f, HandSide::kRight);
  HandPose q = HandPose::Zero();
  Joints3 l, r;
  left.forwardKinematics(q, l);
  right.forwardKinematics(q, r);
  EXPECT_GT(l[4].x(), 20.0f);   // thumb tip at +X on the left hand (types.h)
  EXPECT_LT(r[4].x(), -20.0f);  // and at -X on the right
  q[dof::finger(1, 0)] = 1.2f;  // index MCP flexion
  left.forwardKinematics(q, l);
  right.forwardKinematics(q, r);
  EXPECT_LT(l[8].z(), -20.0f);  // toward the palm (-Z) on both
  EXPECT_LT(r[8].z(), -20.0f);
  q = HandPose::Zero();
  q[dof::finger(1, 1)] = 0.3f;  // index abduction spreads away from the middle finger
  left.forwardKinematics(q, l);
  right.forwardKinematics(q, r);
  EXPECT_GT(l[8].x(), left.finger(1).base.x());
  EXPECT_LT(r[8].x(), right.finger(1).base.x());
}

TEST(HandSide, TheMirroredMeshStaysClosedAndOutwardWithTheSamePatches) {
  const HandModel left = HandModel::create(190.0f, HandSide::kLeft);
  const HandModel right = HandModel::create(190.0f, HandSide::kRight);
  const Mesh& a = left.mesh();
  const Mesh& b = right.mesh();
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(a.trianglePatch, b.trianglePatch);
  EXPECT_EQ(a.vertexBone, b.vertexBone);
  // Signed volume (divergence theorem): positive for counter-clockwise-from-outside winding.
  const auto volume = [](const Mesh& m) {
    double v = 0.0;
    for (const auto& t : m.triangles)
      v += m.vertices[t[0]].cast<double>().dot(m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) / 6.0;
    return v;
  };
  EXPECT_GT(volume(a), 0.0);
  EXPECT_NEAR(volume(b), volume(a), 1e-6 * volume(a));
  // Posed: every right-hand vertex is the mirrored left-hand vertex.
  std::mt19937 rng(9);
  const HandPose q = randomFingers(left, rng);
  PosedMesh pl, pr;
  left.pose(q, pl);
  right.pose(q, pr);
  for (std::size_t i = 0; i < pl.vertices.size(); i += 7) {
    EXPECT_LT((pr.vertices[i] - pl.vertices[i].cwiseProduct(kMirror)).norm(), 1e-3f) << i;
    EXPECT_LT((pr.normals[i] - pl.normals[i].cwiseProduct(kMirror)).norm(), 1e-4f) << i;
  }
}

TEST(HandSide, NamesTheSide) {
  EXPECT_STREQ(toString(HandSide::kLeft), "left");
  EXPECT_STREQ(toString(HandSide::kRight), "right");
}

}  // namespace
}  // namespace chromocap
