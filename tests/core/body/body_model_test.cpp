#include "chromocap/body_model.h"

#include "chromocap/body_layout.h"
#include "chromocap/camera.h"
#include "chromocap/image.h"
#include "chromocap/rasterizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace chromocap {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

BodyModel model(BodyShape shape = {}) {
  Result<BodyModel> m = BodyModel::create(shape);
  EXPECT_TRUE(m.isOk()) << m.message();
  return std::move(*m);
}

// Joints of a pose in the body frame (root at the origin, identity rotation).
BodyJoints3 bodyFrameJoints(const BodyModel& m, BodyPose q) {
  q.head<6>().setZero();
  BodyJoints3 j;
  m.forwardKinematics(q, j);
  return j;
}

TEST(BodyModel, RestSkeletonHasTheShapesArmLengthAndShoulderWidth) {
  const BodyModel m = model({600.0f, 400.0f});
  const BodyJoints3 j = bodyFrameJoints(m, BodyPose::Zero());
  EXPECT_NEAR((j[4] - j[7]).norm(), 400.0f, 1e-3f);                 // shoulders
  EXPECT_NEAR((j[4] - j[6]).norm(), 600.0f, 1e-3f);                 // right arm
  EXPECT_NEAR((j[7] - j[9]).norm(), 600.0f, 1e-3f);                 // left arm
  EXPECT_LT(j[4].x(), 0.0f);                                         // right is -X
  EXPECT_GT(j[7].x(), 0.0f);
  EXPECT_LT(j[6].y(), j[4].y() - 590.0f);                            // arms hang down
  EXPECT_GT(j[3].y(), j[2].y());                                     // head above the neck
}

TEST(BodyModel, ShapeOutsideItsRangeIsRefusedNamingTheField) {
  const Result<BodyModel> m = BodyModel::create({900.0f, 380.0f});
  ASSERT_FALSE(m.isOk());
  EXPECT_NE(m.message().find("armLengthMm"), std::string::npos) << m.message();
}

TEST(BodyModel, ShoulderAbductionRaisesTheArmSidewaysAndFlexionForward) {
  const BodyModel m = model();
  BodyPose q = BodyPose::Zero();
  q[body_dof::arm(0, body_dof::kShoulderAbduction)] = 90 * kDeg;
  q[body_dof::arm(1, body_dof::kShoulderFlex)] = 90 * kDeg;
  const BodyJoints3 j = bodyFrameJoints(m, q);
  const Vec3f right = j[6] - j[4], left = j[9] - j[7];
  EXPECT_NEAR(right.normalized().x(), -1.0f, 1e-4f);  // straight out to the right
  EXPECT_NEAR(left.normalized().z(), 1.0f, 1e-4f);    // straight forward
  // Elbow flexion of the forward arm bends the forearm up.
  q[body_dof::arm(1, body_dof::kElbow)] = 90 * kDeg;
  const BodyJoints3 k = bodyFrameJoints(m, q);
  EXPECT_NEAR((k[9] - k[8]).normalized().y(), 1.0f, 1e-4f);
}

TEST(BodyModel, NeutralPoseFacesTheCameraUpright) {
  const BodyModel m = model();
  BodyJoints3 j;
  m.forwardKinematics(BodyModel::neutralPose(), j);
  EXPECT_LT(j[3].y(), j[0].y());            // head above the pelvis in the image (y down)
  EXPECT_GT(j[7].x(), j[4].x());            // the subject's left on the image's right
  EXPECT_NEAR(j[0].z(), 3000.0f, 1e-3f);
}

TEST(BodyModel, ClampKeepsArticulationWithinLimitsAndUnusedSlotsZero) {
  const BodyModel m = model();
  BodyPose q = BodyPose::Constant(10.0f);
  const BodyPose c = m.clampToLimits(q);
  for (int i = 6; i < kDofCount; ++i) {
    EXPECT_LE(c[i], m.upperLimits()[static_cast<std::size_t>(i)]);
    EXPECT_GE(c[i], m.lowerLimits()[static_cast<std::size_t>(i)]);
  }
  for (int i = body_dof::kUsed; i < kDofCount; ++i) EXPECT_EQ(c[i], 0.0f);
  EXPECT_EQ(c[0], 10.0f);  // global DOFs are not clamped
}

TEST(BodyModel, PosedMeshFollowsTheBonesAndMatchesTheRestMesh) {
  const BodyModel m = model();
  PosedMesh posed;
  m.pose(BodyPose::Zero(), posed);
  ASSERT_EQ(posed.vertices.size(), m.mesh().vertices.size());
  for (std::size_t v = 0; v < posed.vertices.size(); v += 37)
    EXPECT_LT((posed.vertices[v] - m.mesh().vertices[v]).norm(), 1e-3f);
  // A right-wrist vertex of the posed mesh stays within a forearm's radius of the wrist joint.
  BodyPose q = BodyModel::neutralPose();
  q[body_dof::arm(0, body_dof::kShoulderAbduction)] = 120 * kDeg;
  m.pose(q, posed);
  BodyJoints3 j;
  m.forwardKinematics(q, j);
  float nearest = 1e9f;
  for (const Vec3f& v : posed.vertices) nearest = std::min(nearest, (v - j[6]).norm());
  EXPECT_LT(nearest, 45.0f);
}

TEST(BodyModel, EveryShirtPatchIsSeenFromTheFrontOrTheBack) {
  const BodyModel m = model();
  CameraIntrinsics cam;
  Rasterizer r(cam.width, cam.height, static_cast<int>(m.mesh().vertices.size()));
  Image<std::uint8_t> ids(cam.width, cam.height);
  std::array<int, kPatchCount + 1> seen{};
  for (float turn : {0.0f, std::numbers::pi_v<float>}) {
    BodyPose q = BodyModel::neutralPose();
    q[body_dof::arm(0, body_dof::kShoulderAbduction)] = 45 * kDeg;
    q[body_dof::arm(1, body_dof::kShoulderAbduction)] = 45 * kDeg;
    // Turning the body about its vertical axis: compose with a yaw in the body frame.
    const Eigen::Quaternionf r0(Eigen::AngleAxisf(std::numbers::pi_v<float>, Vec3f::UnitX()));
    const Eigen::Quaternionf yaw(Eigen::AngleAxisf(turn, Vec3f::UnitY()));
    const Eigen::AngleAxisf aa(r0 * yaw);
    q.segment<3>(3) = aa.axis() * aa.angle();
    PosedMesh posed;
    m.pose(q, posed);
    RenderTargets t;
    t.patchIds = ids.view();
    ASSERT_EQ(r.render(m.mesh(), posed, cam, t), RenderStatus::kOk);
    for (int y = 0; y < cam.height; ++y)
      for (int x = 0; x < cam.width; ++x) ++seen[ids.at(x, y)];
  }
  for (int p = 1; p <= kPatchCount; ++p)
    EXPECT_GE(seen[static_cast<std::size_t>(p)], 40) << kBodyPatchNames[static_cast<std::size_t>(p - 1)];
}

}  // namespace
}  // namespace chromocap
