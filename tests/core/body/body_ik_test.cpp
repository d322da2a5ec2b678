// BodyIk (core/src/body/body_ik.h): two views of known constraint vertices recover the pose.
#include "body/body_ik.h"

#include "chromocap/body_model.h"
#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include <numbers>

namespace chromocap::body {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

StereoRig rig() {
  StereoRig r;
  for (int v = 0; v < kBodyViews; ++v) {
    const float side = v == 0 ? -1.0f : 1.0f;
    Eigen::Isometry3f cameraToStage = Eigen::Isometry3f::Identity();
    cameraToStage.translation() = Vec3f(side * 1000.0f, 0, 0);
    cameraToStage.linear() = Eigen::AngleAxisf(-side * 0.32f, Vec3f::UnitY()).toRotationMatrix();
    r.stageToCamera[static_cast<std::size_t>(v)] = cameraToStage.inverse();
  }
  return r;
}

BodyPose truePose() {
  BodyPose q = BodyModel::neutralPose();
  q[body_dof::arm(0, body_dof::kShoulderAbduction)] = 70 * kDeg;
  q[body_dof::arm(0, body_dof::kElbow)] = 40 * kDeg;
  q[body_dof::arm(1, body_dof::kShoulderFlex)] = 60 * kDeg;
  q[body_dof::arm(1, body_dof::kElbow)] = 80 * kDeg;
  q[body_dof::kSpineTwist] = 10 * kDeg;
  return q;
}

// One constraint per patch and view: the patch's first vertex, seen where the true pose puts it.
int constraintsOf(const BodyModel& m, const StereoRig& r, const BodyPose& q, BodyConstraint* out,
                  const BodyPose* view1Pose = nullptr) {
  std::array<Eigen::Isometry3f, kBodyBoneCount> bones, bones1;
  m.boneTransforms(q, bones);
  m.boneTransforms(view1Pose ? *view1Pose : q, bones1);
  std::array<int, kPatchCount + 1> firstVertex;
  firstVertex.fill(-1);
  for (std::size_t t = 0; t < m.mesh().triangles.size(); ++t) {
    const std::uint8_t p = m.mesh().trianglePatch[t];
    if (p != 0 && firstVertex[p] < 0) firstVertex[p] = static_cast<int>(m.mesh().triangles[t][1]);
  }
  int n = 0;
  for (int v = 0; v < kBodyViews; ++v)
    for (int p = 1; p <= kPatchCount; ++p) {
      const auto vertex = static_cast<std::uint32_t>(firstVertex[static_cast<std::size_t>(p)]);
      const Vec3f stage = (v == 0 ? bones : bones1)[m.mesh().vertexBone[vertex]] * m.localVertices()[vertex];
      const Vec3f cam = r.stageToCamera[static_cast<std::size_t>(v)] * stage;
      out[n++] = {static_cast<std::uint8_t>(v), vertex,
                  r.cameras[static_cast<std::size_t>(v)].project(cam.cast<double>()).cast<float>()};
    }
  return n;
}

double jointError(const BodyModel& m, const BodyPose& a, const BodyPose& b) {
  BodyJoints3 ja, jb;
  m.forwardKinematics(a, ja);
  m.forwardKinematics(b, jb);
  double s = 0;
  for (int j = 0; j < kBodyJointCount; ++j) s += (ja[static_cast<std::size_t>(j)] - jb[static_cast<std::size_t>(j)]).squaredNorm();
  return std::sqrt(s / kBodyJointCount);
}

TEST(BodyIk, TwoViewsRecoverAPerturbedPoseIncludingDepth) {
  Result<BodyModel> m = BodyModel::create();
  ASSERT_TRUE(m.isOk());
  const StereoRig r = rig();
  const BodyPose truth = truePose();
  std::array<BodyConstraint, kMaxBodyConstraints> c{};
  const int n = constraintsOf(*m, r, truth, c.data());
  BodyPose start = truth;
  start.head<3>() += Vec3f(80, -50, 300);  // 30 cm too far: a monocular depth error
  for (int k = 6; k < body_dof::kUsed; ++k) start[k] += (k % 2 ? 0.15f : -0.12f);
  start = m->clampToLimits(start);
  BodyIk ik(*m, r, {}, 15);
  BodyIkProblem p;
  p.start = start;
  p.constraints = c.data();
  p.constraintCount = n;
  const BodyIkResult res = ik.solve(p);
  EXPECT_GT(res.initialRmsPx, 10.0);
  EXPECT_LT(res.finalRmsPx, 0.5);
  // The head carries no patch: its two DOFs follow the start, so the head top keeps a few mm.
  EXPECT_LT(jointError(*m, res.pose, truth), 15.0) << "start error " << jointError(*m, start, truth);
}

TEST(BodyIk, ALaggingViewIsFittedToThePoseExtrapolatedFromThePreviousFrame) {
  Result<BodyModel> m = BodyModel::create();
  ASSERT_TRUE(m.isOk());
  const StereoRig r = rig();
  const BodyPose truth = truePose();
  BodyPose previous = truth;  // one frame earlier: the right arm 6 degrees lower, 20 mm left
  previous[body_dof::arm(0, body_dof::kShoulderAbduction)] -= 6 * kDeg;
  previous[0] -= 20.0f;
  BodyPose view1 = truth;     // view 1 saw it 0.9 frame later
  view1.head<3>() += 0.9f * (truth.head<3>() - previous.head<3>());
  view1.segment<13>(6) += 0.9f * (truth.segment<13>(6) - previous.segment<13>(6));
  std::array<BodyConstraint, kMaxBodyConstraints> c{};
  const int n = constraintsOf(*m, r, truth, c.data(), &view1);
  BodyIk ik(*m, r, {}, 15);
  BodyIkProblem p;
  p.start = previous;
  p.previous = previous;
  p.constraints = c.data();
  p.constraintCount = n;
  const double ignored = jointError(*m, ik.solve(p).pose, truth);
  p.viewLead = {0.0f, 0.9f};
  const double modelled = jointError(*m, ik.solve(p).pose, truth);
  EXPECT_LT(modelled, 0.5 * ignored) << modelled << " vs " << ignored;
}

TEST(BodyIk, WithoutConstraintsThePriorHoldsThePose) {
  Result<BodyModel> m = BodyModel::create();
  ASSERT_TRUE(m.isOk());
  BodyIk ik(*m, rig(), {}, 5);
  BodyIkProblem p;
  p.prior = truePose();
  p.start = BodyModel::neutralPose();
  const BodyIkResult res = ik.solve(p);
  EXPECT_LT(jointError(*m, res.pose, truePose()), 1.0);
}

}  // namespace
}  // namespace chromocap::body
