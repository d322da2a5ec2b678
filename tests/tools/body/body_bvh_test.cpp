// Body BVH (tools/export/bvh_body.h) read back by the general BVH reader of bvh.h: the
// composed joint rotations and offsets give the model's joints.
#include "bvh.h"
#include "bvh_body.h"
#include "hand_rig.h"

#include "chromocap/body_model.h"

#include <gtest/gtest.h>

namespace chromocap::exporting {
namespace {

TEST(BodyBvh, ParsedMotionReproducesTheModelsJoints) {
  Result<BodyModel> m = BodyModel::create({600.0f, 400.0f});
  ASSERT_TRUE(m.isOk());
  BodyPose q = BodyModel::neutralPose();
  q[body_dof::arm(0, body_dof::kShoulderAbduction)] = 1.2f;
  q[body_dof::arm(0, body_dof::kElbow)] = 0.7f;
  q[body_dof::arm(1, body_dof::kShoulderFlex)] = 0.9f;
  q[body_dof::arm(1, body_dof::kShoulderTwist)] = 0.4f;
  q[body_dof::kSpineTwist] = 0.3f;
  const std::vector<BodyPose> poses{BodyModel::neutralPose(), q};
  const std::string text = formatBodyBvh(*m, poses, 1.0 / 30.0);
  Result<BvhFile> file = parseBvh(text, "body.bvh");
  ASSERT_TRUE(file.isOk()) << file.message();
  ASSERT_EQ(file->frames.size(), 2u);
  const std::vector<BvhJointMotion> motion = bvhFrameMotion(*file, 1);
  // World transform of each BVH joint, parents first.
  std::vector<Eigen::Isometry3f> world(file->joints.size());
  for (std::size_t i = 0; i < file->joints.size(); ++i) {
    const BvhJoint& j = file->joints[i];
    Eigen::Isometry3f local = Eigen::Isometry3f::Identity();
    local.linear() = motion[i].rotation;
    local.translation() = j.parent < 0 ? motion[i].position : j.offset;
    world[i] = j.parent < 0 ? local : world[static_cast<std::size_t>(j.parent)] * local;
  }
  BodyJoints3 joints;
  m->forwardKinematics(q, joints);
  const auto find = [&](const std::string& name) {
    for (std::size_t i = 0; i < file->joints.size(); ++i)
      if (file->joints[i].name == name) return i;
    ADD_FAILURE() << name;
    return std::size_t{0};
  };
  const Mat3f c = cameraToWorld();
  EXPECT_LT((world[find("RightElbow")].translation() - c * joints[5]).norm(), 0.5f);
  EXPECT_LT((world[find("LeftElbow")].translation() - c * joints[8]).norm(), 0.5f);
  // The End Site below the right elbow is the right wrist.
  const std::size_t end = find("RightElbow") + 1;
  ASSERT_EQ(file->joints[end].name, "End Site");
  EXPECT_LT((world[find("RightElbow")] * file->joints[end].offset - c * joints[6]).norm(), 0.5f);
}

}  // namespace
}  // namespace chromocap::exporting
