// tools/export: the glTF binary and BVH writers, read back by tinygltf's loader and by our
// BVH reader; poses must survive the round trip within 0.1 degree.
#include "bvh.h"
#include "gltf_export.h"
#include "session_file.h"

#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include <random>

namespace chromocap::exporting {
namespace {

constexpr double kTenthDegree = 0.1 * M_PI / 180.0;

std::vector<HandPose> randomPoses(const HandModel& model, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<HandPose> poses;
  for (int i = 0; i < n; ++i) {
    HandPose q = HandModel::neutralPose();
    for (int d = dof::kFirstFinger; d < kDofCount; ++d)
      q[d] = model.lowerLimits()[static_cast<std::size_t>(d)] +
             u(rng) * (model.upperLimits()[static_cast<std::size_t>(d)] - model.lowerLimits()[static_cast<std::size_t>(d)]);
    q.head<3>() = Vec3f(200 * u(rng) - 100, 200 * u(rng) - 100, 400 + 400 * u(rng));
    setPoseRotation(q, Eigen::Quaternionf(Eigen::Vector4f::Random().normalized()));
    poses.push_back(q);
  }
  return poses;
}

void expectSamePose(const HandPose& a, const HandPose& b, const std::string& what) {
  EXPECT_LT((a.head<3>() - b.head<3>()).norm(), 0.01f) << what;
  EXPECT_LT(poseRotation(a).angularDistance(poseRotation(b)), kTenthDegree) << what;
  for (int d = dof::kFirstFinger; d < kDofCount; ++d) EXPECT_NEAR(a[d], b[d], kTenthDegree) << what << " dof " << d;
}

std::span<const std::byte> asBytes(const std::vector<std::byte>& v) { return {v.data(), v.size()}; }

class Export : public ::testing::Test {
 protected:
  HandModel model_ = HandModel::create();
  HandRig rig_{model_, defaultGlove()};
};

TEST_F(Export, RigReproducesTheModelsBones) {
  for (const HandPose& q : randomPoses(model_, 20, 3)) {
    std::array<Eigen::Isometry3f, kBoneCount> world;
    model_.boneTransforms(q, world);
    const auto local = rig_.localTransforms(q);
    std::array<Eigen::Isometry3f, kBoneCount> composed;
    std::array<Mat3f, kBoneCount> rotations;
    for (int b = 0; b < kBoneCount; ++b) {
      const int p = parentBone(b);
      composed[static_cast<std::size_t>(b)] = p < 0 ? local[static_cast<std::size_t>(b)] : composed[static_cast<std::size_t>(p)] * local[static_cast<std::size_t>(b)];
      const Eigen::Isometry3f expected = Eigen::Isometry3f(Eigen::Isometry3f::Identity()).rotate(cameraToWorld()) * world[static_cast<std::size_t>(b)];
      EXPECT_LT((composed[static_cast<std::size_t>(b)].matrix() - expected.matrix()).norm(), 1e-3f);
      rotations[static_cast<std::size_t>(b)] = local[static_cast<std::size_t>(b)].linear();
    }
    expectSamePose(poseFromLocalRotations(model_, local[kPalmBone], rotations), q, "rig");
  }
}

TEST_F(Export, PosedGlbReadsBackWithTheSameVerticesAndPose) {
  const HandPose q = randomPoses(model_, 1, 5)[0];
  Result<std::vector<std::byte>> glb = posedGlb(rig_, defaultGlove(), q, CameraIntrinsics{});
  ASSERT_TRUE(glb) << glb.message();
  EXPECT_EQ(std::memcmp(glb->data(), "glTF", 4), 0);
  Result<GlbContents> back = readGlb(asBytes(*glb), model_, "posed.glb");
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->cameras, 1);
  EXPECT_EQ(back->materials, kColourCount);
  EXPECT_TRUE(back->animation.empty());
  expectSamePose(back->pose, q, "posed glb");
  PosedMesh posed;
  model_.pose(q, posed);
  ASSERT_EQ(back->worldVertices.size(), posed.vertices.size());
  // Vertices come bone by bone; compare as sets through the nearest posed vertex.
  for (std::size_t i = 0; i < back->worldVertices.size(); i += 37) {
    const Vec3f v = cameraToWorld().transpose() * back->worldVertices[i];
    float best = 1e9f;
    for (const Vec3f& p : posed.vertices) best = std::min(best, (p - v).norm());
    EXPECT_LT(best, 0.01f);
  }
}

TEST_F(Export, AnimatedGlbRoundTripsEveryKey) {
  const std::vector<HandPose> poses = randomPoses(model_, 12, 7);
  std::vector<double> times;
  for (std::size_t i = 0; i < poses.size(); ++i) times.push_back(static_cast<double>(i) / 30.0);
  Result<std::vector<std::byte>> glb = animatedGlb(rig_, defaultGlove(), poses, times, CameraIntrinsics{});
  ASSERT_TRUE(glb) << glb.message();
  Result<GlbContents> back = readGlb(asBytes(*glb), model_, "anim.glb");
  ASSERT_TRUE(back) << back.message();
  ASSERT_EQ(back->animation.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(back->times[i], times[i], 1e-6);
    expectSamePose(back->animation[i], poses[i], "key " + std::to_string(i));
  }
  const double badTimes[] = {0.0, 0.0};
  EXPECT_FALSE(animatedGlb(rig_, defaultGlove(), std::span(poses).first(2), badTimes, CameraIntrinsics{}));
}

TEST_F(Export, BvhRoundTripsWithinATenthOfADegree) {
  const std::vector<HandPose> poses = randomPoses(model_, 40, 11);
  const std::string text = formatBvh(model_, poses, 1.0 / 30.0);
  Result<BvhFile> file = parseBvh(text, "session.bvh");
  ASSERT_TRUE(file) << file.message();
  EXPECT_EQ(file->joints.size(), static_cast<std::size_t>(kJointCount));  // 16 joints + 5 end sites
  EXPECT_NEAR(file->frameTime, 1.0 / 30.0, 1e-6);
  // The hierarchy's rest pose is the model's: the fingertips' end sites sum to the joints.
  Joints3 rest;
  HandPose zero = HandPose::Zero();
  model_.forwardKinematics(zero, rest);
  Vec3f tip = Vec3f::Zero();
  for (int j = static_cast<int>(file->joints.size()) - 1; j >= 0; j = file->joints[static_cast<std::size_t>(j)].parent)
    tip += file->joints[static_cast<std::size_t>(j)].offset;
  EXPECT_LT((tip - rest[20]).norm(), 1e-3f);  // the last end site is the little fingertip
  Result<std::vector<HandPose>> back = bvhPoses(model_, *file, "session.bvh");
  ASSERT_TRUE(back) << back.message();
  ASSERT_EQ(back->size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) expectSamePose((*back)[i], poses[i], "frame " + std::to_string(i));
}

TEST(BvhReader, ErrorsNameTheLine) {
  Result<BvhFile> f = parseBvh("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n", "bad.bvh");
  ASSERT_FALSE(f);
  EXPECT_EQ(f.message(), "bad.bvh:4: OFFSET needs three numbers");
  f = parseBvh("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1\n", "short.bvh");
  ASSERT_FALSE(f);
  EXPECT_EQ(f.message(), "short.bvh: Frames: says 2, the file has 1");
  f = parseBvh("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Wrotation\n", "w.bvh");
  ASSERT_FALSE(f);
  EXPECT_EQ(f.message(), "w.bvh:5: unknown channel 'Wrotation'");
}

TEST(SessionFile, ParsesTrackOutputAndHoldsLostFrames) {
  std::string dofs = "[1,2,600,0,0,0";
  for (int i = 6; i < kDofCount; ++i) dofs += ",0.1";
  dofs += "]";
  const std::string text =
      "{\"frame\":0,\"timestampNs\":1000,\"found\":true,\"confidence\":0.9,\"dofs\":" + dofs + ",\"joints3\":[],\"joints2\":[]}\n"
      "{\"frame\":1,\"timestampNs\":34334333,\"found\":false,\"confidence\":0,\"dofs\":" + dofs + "}\n";
  Result<std::vector<SessionFrame>> frames = parseSession(text, "track.jsonl");
  ASSERT_TRUE(frames) << frames.message();
  ASSERT_EQ(frames->size(), 2u);
  EXPECT_FLOAT_EQ((*frames)[0].pose[2], 600.0f);
  const std::vector<double> t = frameTimes(*frames, 30.0);
  EXPECT_NEAR(t[1], 0.0343333, 1e-6);
  Result<std::vector<HandPose>> held = heldPoses(*frames, "track.jsonl");
  ASSERT_TRUE(held);
  EXPECT_EQ((*held)[1], (*frames)[0].pose);

  Result<std::vector<SessionFrame>> bad = parseSession(text + "{\"frame\":2,\"timestampNs\":1,\"found\":true,\"dofs\":[1,2]}\n", "track.jsonl");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.message(), "track.jsonl:3: \"dofs\" must be an array of 26 numbers");
  bad = parseSession("not json\n", "t.jsonl");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.message(), "t.jsonl:1: not a JSON object");
}

TEST(SessionFile, PosesFileErrorsNameTheLine) {
  std::string line = "0 0 600";
  for (int i = 3; i < kDofCount; ++i) line += " 0";
  Result<std::vector<HandPose>> p = parsePoses("# poses\n" + line + "\n" + line + ",\n", "p.txt");
  ASSERT_TRUE(p) << p.message();
  EXPECT_EQ(p->size(), 2u);
  p = parsePoses(line + "\n1 2 x\n", "p.txt");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.message(), "p.txt:2: 'x' is not a number");
  p = parsePoses("1 2 3\n", "p.txt");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.message(), "p.txt:1: a pose is 26 numbers (got 3)");
}

}  // namespace
}  // namespace chromocap::exporting
