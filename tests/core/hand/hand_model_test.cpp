#include "chromocap/hand_model.h"

#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace chromocap {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
constexpr int kTip = 3;

int joint(int finger, int k) { return 1 + 4 * finger + k; }

Joints3 jointsAt(const HandModel& m, const HandPose& q) {
  Joints3 j;
  m.forwardKinematics(q, j);
  return j;
}

// A random pose inside the joint limits with a random global pose in front of the camera.
HandPose randomPose(const HandModel& m, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  HandPose q = HandPose::Zero();
  q.segment<3>(0) = Vec3f(200 * u(rng) - 100, 200 * u(rng) - 100, 500 + 300 * u(rng));
  q.segment<3>(3) = Vec3f(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f) * 4.0f;
  for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    q[i] = m.lowerLimits()[k] + u(rng) * (m.upperLimits()[k] - m.lowerLimits()[k]);
  }
  return q;
}

TEST(HandModel, MiddleFingerBonesSumToTheHandLength) {
  for (float length : {170.0f, 190.0f, 290.0f}) {
    const HandModel m = HandModel::create(length);
    const FingerChain& middle = m.finger(2);
    EXPECT_NEAR(middle.base.norm() + middle.length[0] + middle.length[1] + middle.length[2],
                length, 1e-3f * length);
    const Joints3 j = jointsAt(m, HandPose::Zero());
    EXPECT_NEAR((j[static_cast<std::size_t>(joint(2, kTip))] - Vec3f(0, length, 0)).norm(), 0.0f,
                1e-3f * length);
    EXPECT_FLOAT_EQ(m.handLengthMm(), length);
  }
}

TEST(HandModel, FlatHandJointsLieInThePalmPlane) {
  const HandModel m = HandModel::create();
  const Joints3 j = jointsAt(m, HandPose::Zero());
  for (std::size_t i = 0; i < j.size(); ++i) EXPECT_NEAR(j[i].z(), 0.0f, 1e-4f) << "joint " << i;
  // Left hand, back of the hand toward +Z: the thumb is on the +X side, the little finger -X.
  EXPECT_GT(j[static_cast<std::size_t>(joint(0, kTip))].x(), 40.0f);
  EXPECT_LT(j[static_cast<std::size_t>(joint(4, kTip))].x(), -25.0f);
  for (int f = 1; f < kFingerCount; ++f) {
    EXPECT_GT(j[static_cast<std::size_t>(joint(f, kTip))].y(),
              j[static_cast<std::size_t>(joint(f, 0))].y() + 50.0f) << "finger " << f;
  }
}

TEST(HandModel, FlexingTheIndexMcpCurlsTheFingerTowardThePalm) {
  const HandModel m = HandModel::create();
  HandPose q = HandPose::Zero();
  q[dof::finger(1, 0)] = 90.0f * kDeg;
  const Joints3 j = jointsAt(m, q);
  const Vec3f mcp = j[static_cast<std::size_t>(joint(1, 0))];
  const Vec3f tip = j[static_cast<std::size_t>(joint(1, kTip))];
  const FingerChain& index = m.finger(1);
  const float fingerLength = index.length[0] + index.length[1] + index.length[2];
  // Palm side is -Z: the straight finger now points straight out of the palm.
  EXPECT_NEAR(tip.z(), -fingerLength, 1e-3f);
  EXPECT_NEAR(tip.y(), mcp.y(), 1e-3f);
  // Curling the PIP as well brings the tip back toward the wrist.
  q[dof::finger(1, 2)] = 90.0f * kDeg;
  EXPECT_LT(jointsAt(m, q)[static_cast<std::size_t>(joint(1, kTip))].y(), mcp.y() - 20.0f);
}

TEST(HandModel, PositiveAbductionSpreadsFingersInThePalmPlane) {
  const HandModel m = HandModel::create();
  const Joints3 flat = jointsAt(m, HandPose::Zero());
  HandPose q = HandPose::Zero();
  for (int f = 1; f < kFingerCount; ++f) q[dof::finger(f, 1)] = 15.0f * kDeg;
  const Joints3 spread = jointsAt(m, q);
  const auto dx = [&](int f) {
    const auto t = static_cast<std::size_t>(joint(f, kTip));
    EXPECT_NEAR(spread[t].z(), 0.0f, 1e-4f);
    return spread[t].x() - flat[t].x();
  };
  EXPECT_GT(dx(1), 10.0f);   // index toward the thumb
  EXPECT_GT(dx(2), 10.0f);   // middle toward the thumb
  EXPECT_LT(dx(3), -10.0f);  // ring toward the little finger
  EXPECT_LT(dx(4), -10.0f);  // little away from the ring
}

TEST(HandModel, ThumbCmcAbductionIsPalmarAndFlexionCrossesThePalm) {
  const HandModel m = HandModel::create();
  const auto tip = static_cast<std::size_t>(joint(0, kTip));
  const Vec3f flat = jointsAt(m, HandPose::Zero())[tip];
  HandPose q = HandPose::Zero();
  q[dof::finger(0, 1)] = 45.0f * kDeg;
  EXPECT_LT(jointsAt(m, q)[tip].z(), flat.z() - 30.0f);
  q = HandPose::Zero();
  q[dof::finger(0, 0)] = 45.0f * kDeg;
  const Vec3f flexed = jointsAt(m, q)[tip];
  EXPECT_LT(flexed.x(), flat.x() - 30.0f);
  EXPECT_LT(flexed.z(), flat.z());
}

TEST(HandModel, JointPositionsScaleWithHandLength) {
  const HandModel small = HandModel::create(190.0f);
  const HandModel large = HandModel::create(285.0f);
  std::mt19937 rng(7);
  HandPose q = randomPose(small, rng);
  q.segment<3>(0).setZero();
  const Joints3 a = jointsAt(small, q);
  const Joints3 b = jointsAt(large, q);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR((b[i] - 1.5f * a[i]).norm(), 0.0f, 1e-3f) << "joint " << i;
  }
}

TEST(HandModel, NeutralPoseShowsThePalmUprightAtSixHundredMillimetres) {
  const HandModel m = HandModel::create();
  const HandPose q = HandModel::neutralPose();
  const Joints3 j = jointsAt(m, q);
  EXPECT_NEAR((j[0] - Vec3f(0, 0, 600)).norm(), 0.0f, 1e-3f);
  // Fingers point up in the image (camera -y), the palm normal (-Z of the hand) faces the
  // camera (-z), and a left hand seen palm-first has its thumb on the image left (-x).
  EXPECT_NEAR(j[static_cast<std::size_t>(joint(2, kTip))].y(), -190.0f, 1e-2f);
  EXPECT_NEAR((poseRotation(q) * -Vec3f::UnitZ()).z(), -1.0f, 1e-5f);
  EXPECT_LT(j[static_cast<std::size_t>(joint(0, kTip))].x(), -40.0f);
}

// The skeleton and the skin agree: each joint lies within the posed vertices of the bones
// it connects (for the fingertip: the distal bone, whose capsule ends at the tip).
TEST(HandModel, JointsLieInsideTheirPosedSegments) {
  const HandModel m = HandModel::create();
  std::mt19937 rng(11);
  PosedMesh posed;
  for (int trial = 0; trial < 20; ++trial) {
    const HandPose q = randomPose(m, rng);
    m.pose(q, posed);
    const Joints3 j = jointsAt(m, q);
    std::array<Eigen::AlignedBox3f, kBoneCount> box;
    for (std::size_t v = 0; v < posed.vertices.size(); ++v) {
      box[m.mesh().vertexBone[v]].extend(posed.vertices[v]);
    }
    EXPECT_TRUE(box[kPalmBone].contains(j[0]));
    for (int f = 0; f < kFingerCount; ++f) {
      for (int k = 0; k < 4; ++k) {
        const Vec3f p = j[static_cast<std::size_t>(joint(f, k))];
        const auto below = static_cast<std::size_t>(fingerBone(f, std::min(k, 2)));
        Eigen::AlignedBox3f tolerant = box[below];
        tolerant.extend(tolerant.min() - Vec3f::Constant(0.5f));
        tolerant.extend(tolerant.max() + Vec3f::Constant(0.5f));
        EXPECT_TRUE(tolerant.contains(p)) << "finger " << f << " joint " << k;
        if (k >= 1 && k <= 2) {
          EXPECT_TRUE(box[static_cast<std::size_t>(fingerBone(f, k - 1))].contains(p));
        }
      }
    }
  }
}

TEST(HandModel, PosedMeshIsTheRestMeshMovedRigidlyPerBone) {
  const HandModel m = HandModel::create();
  const HandPose q = HandModel::neutralPose();
  PosedMesh posed;
  m.pose(q, posed);
  ASSERT_EQ(posed.vertices.size(), m.mesh().vertices.size());
  const Eigen::Quaternionf r = poseRotation(q);
  const Vec3f t = q.segment<3>(0);
  for (std::size_t v = 0; v < posed.vertices.size(); ++v) {
    // All finger angles are zero, so every bone moves with the root.
    ASSERT_NEAR((posed.vertices[v] - (r * m.mesh().vertices[v] + t)).norm(), 0.0f, 1e-3f);
    ASSERT_NEAR((posed.normals[v] - r * m.mesh().normals[v]).norm(), 0.0f, 1e-5f);
  }
}

TEST(HandModel, PoseReusesASizedPosedMesh) {
  const HandModel m = HandModel::create();
  PosedMesh posed;
  m.pose(HandModel::neutralPose(), posed);
  const Vec3f* vertices = posed.vertices.data();
  const Vec3f* normals = posed.normals.data();
  std::mt19937 rng(3);
  for (int i = 0; i < 5; ++i) m.pose(randomPose(m, rng), posed);
  EXPECT_EQ(posed.vertices.data(), vertices);
  EXPECT_EQ(posed.normals.data(), normals);
}

TEST(HandModel, ClampToLimitsBoundsFingerAnglesAndLeavesTheGlobalPose) {
  const HandModel m = HandModel::create();
  HandPose q = HandModel::neutralPose();
  q[dof::kTx] = 1e6f;
  q[dof::finger(1, 0)] = 3.0f;    // far past MCP flexion
  q[dof::finger(3, 1)] = -2.0f;   // far past ring abduction
  q[dof::finger(2, 2)] = 0.5f;    // inside
  EXPECT_FALSE(m.withinLimits(q));
  const HandPose c = m.clampToLimits(q);
  EXPECT_TRUE(m.withinLimits(c));
  EXPECT_FLOAT_EQ(c[dof::kTx], 1e6f);
  EXPECT_FLOAT_EQ(c[dof::kRz], q[dof::kRz]);
  EXPECT_FLOAT_EQ(c[dof::finger(1, 0)], m.upperLimits()[dof::finger(1, 0)]);
  EXPECT_FLOAT_EQ(c[dof::finger(3, 1)], m.lowerLimits()[dof::finger(3, 1)]);
  EXPECT_FLOAT_EQ(c[dof::finger(2, 2)], 0.5f);
  // The limits are anatomical: a fist (about 90 degrees at MCP and PIP) is reachable, the
  // fingers cannot bend far backwards.
  for (int f = 1; f < kFingerCount; ++f) {
    EXPECT_GE(m.upperLimits()[dof::finger(f, 0)], 85.0f * kDeg);
    EXPECT_GE(m.upperLimits()[dof::finger(f, 2)], 100.0f * kDeg);
    EXPECT_GE(m.lowerLimits()[dof::finger(f, 0)], -40.0f * kDeg);
    EXPECT_GE(m.lowerLimits()[dof::finger(f, 2)], -10.0f * kDeg);
  }
}

}  // namespace
}  // namespace chromocap
