#include "chromocap/hand_model.h"
#include "chromocap/patch_layout.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>

namespace chromocap {
namespace {

class GloveMesh : public ::testing::Test {
 protected:
  const HandModel model_ = HandModel::create(190.0f);
  const Mesh& mesh_ = model_.mesh();

  std::array<Vec3f, kBoneCount> boneCentroids() const {
    std::array<Vec3f, kBoneCount> sum;
    std::array<int, kBoneCount> count{};
    sum.fill(Vec3f::Zero());
    for (std::size_t v = 0; v < mesh_.vertices.size(); ++v) {
      sum[mesh_.vertexBone[v]] += mesh_.vertices[v];
      ++count[mesh_.vertexBone[v]];
    }
    for (std::size_t b = 0; b < sum.size(); ++b) sum[b] /= static_cast<float>(count[b]);
    return sum;
  }
};

TEST_F(GloveMesh, HasConsistentArraysAndAHandLikeSize) {
  EXPECT_EQ(mesh_.normals.size(), mesh_.vertices.size());
  EXPECT_EQ(mesh_.vertexBone.size(), mesh_.vertices.size());
  EXPECT_EQ(mesh_.trianglePatch.size(), mesh_.triangles.size());
  EXPECT_GE(mesh_.triangles.size(), 3000u);
  EXPECT_LE(mesh_.triangles.size(), 8000u);
  EXPECT_GE(mesh_.vertices.size(), 1500u);
  EXPECT_LE(mesh_.vertices.size(), 4500u);
  Eigen::AlignedBox3f box;
  for (const Vec3f& v : mesh_.vertices) box.extend(v);
  // Rest pose in the hand frame: from just below the wrist crease to the middle fingertip;
  // a hand breadth (with the thumb splayed) of roughly half the length; 20-30 mm thick.
  EXPECT_NEAR(box.max().y(), 190.0f, 0.5f);
  EXPECT_LT(box.min().y(), 0.0f);
  EXPECT_GT(box.min().y(), -15.0f);
  EXPECT_GT(box.sizes().x(), 90.0f);
  EXPECT_LT(box.sizes().x(), 140.0f);
  EXPECT_GT(box.sizes().z(), 20.0f);
  EXPECT_LT(box.sizes().z(), 32.0f);
}

// Watertight per segment: every directed edge of a bone's triangles has exactly one opposite
// (so every undirected edge is shared by two triangles, consistently oriented), and no
// triangle mixes bones.
TEST_F(GloveMesh, EverySegmentIsClosedAndConsistentlyOriented) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh_.triangles) {
    ASSERT_EQ(mesh_.vertexBone[t[0]], mesh_.vertexBone[t[1]]);
    ASSERT_EQ(mesh_.vertexBone[t[0]], mesh_.vertexBone[t[2]]);
    for (int e = 0; e < 3; ++e) ++directed[{t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]}];
  }
  for (const auto& [edge, count] : directed) {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " repeated";
    const auto opposite = directed.find({edge.second, edge.first});
    ASSERT_NE(opposite, directed.end()) << "open edge " << edge.first << "-" << edge.second;
  }
}

TEST_F(GloveMesh, NormalsAndWindingPointOutward) {
  const auto centroid = boneCentroids();
  for (std::size_t v = 0; v < mesh_.vertices.size(); ++v) {
    ASSERT_NEAR(mesh_.normals[v].norm(), 1.0f, 1e-4f);
    const Vec3f out = mesh_.vertices[v] - centroid[mesh_.vertexBone[v]];
    ASSERT_GT(mesh_.normals[v].dot(out), 0.0f) << "vertex " << v;
  }
  for (const auto& t : mesh_.triangles) {
    const Vec3f a = mesh_.vertices[t[0]], b = mesh_.vertices[t[1]], c = mesh_.vertices[t[2]];
    const Vec3f faceNormal = (b - a).cross(c - a);
    ASSERT_GT(faceNormal.dot((a + b + c) / 3.0f - centroid[mesh_.vertexBone[t[0]]]), 0.0f);
  }
}

TEST_F(GloveMesh, EveryPatchIsPresentAndOnTheRightPartOfTheHand) {
  std::array<int, kPatchCount + 1> count{};
  for (std::size_t i = 0; i < mesh_.triangles.size(); ++i) {
    const int p = mesh_.trianglePatch[i];
    ASSERT_GE(p, 1);
    ASSERT_LE(p, kPatchCount);
    ++count[static_cast<std::size_t>(p)];
    const auto& t = mesh_.triangles[i];
    const int bone = mesh_.vertexBone[t[0]];
    const Vec3f c = (mesh_.vertices[t[0]] + mesh_.vertices[t[1]] + mesh_.vertices[t[2]]) / 3.0f;
    if (p <= 10) {
      const int finger = (p - 1) / 2;
      ASSERT_TRUE(bone >= fingerBone(finger, 0) && bone <= fingerBone(finger, 2)) << "patch " << p;
      const int excluded = patch::isFingerTip(p) ? fingerBone(finger, 0) : fingerBone(finger, 2);
      ASSERT_NE(bone, excluded) << "patch " << p;
    } else {
      ASSERT_EQ(bone, kPalmBone) << "patch " << p;
      ASSERT_EQ(patch::isBackOfHand(p), c.z() > 0.0f) << "patch " << p;
    }
  }
  for (int p = 1; p <= kPatchCount; ++p) {
    EXPECT_GE(count[static_cast<std::size_t>(p)], 20) << kPatchNames[static_cast<std::size_t>(p - 1)];
  }
}

TEST_F(GloveMesh, FingerWidthsAreAnatomical) {
  // Width across the index finger at its base and near its tip (rest pose: along hand X).
  float baseMin = 1e9f, baseMax = -1e9f, tipMin = 1e9f, tipMax = -1e9f;
  const FingerChain& index = model_.finger(1);
  const float tipY = index.base.y() + index.length[0] + index.length[1] + index.length[2];
  for (std::size_t v = 0; v < mesh_.vertices.size(); ++v) {
    const Vec3f& p = mesh_.vertices[v];
    if (mesh_.vertexBone[v] == fingerBone(1, 0) && std::abs(p.y() - index.base.y()) < 2.0f) {
      baseMin = std::min(baseMin, p.x());
      baseMax = std::max(baseMax, p.x());
    }
    if (mesh_.vertexBone[v] == fingerBone(1, 2) && p.y() > tipY - 10.0f && p.y() < tipY - 6.0f) {
      tipMin = std::min(tipMin, p.x());
      tipMax = std::max(tipMax, p.x());
    }
  }
  EXPECT_GT(baseMax - baseMin, 15.0f);
  EXPECT_LT(baseMax - baseMin, 20.5f);
  EXPECT_GT(tipMax - tipMin, 11.0f);
  EXPECT_LT(tipMax - tipMin, 15.5f);
}

}  // namespace
}  // namespace chromocap
