// BlendStage: Eq. 4.1 without a previous pose (the first frame, the first after a loss), and
// with q_h the neighbours re-weighted by it in the camera frame the crop turns them into
// (§4.3.1 before the blend, temporal_blend.h).
#include "tracker/blend_stage.h"

#include "../database/database_test_support.h"
#include "chromocap/pose_math.h"
#include "tracker/place_in_camera.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <algorithm>
#include <array>

namespace chromocap::tracking {
namespace {

class BlendStageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = testing::openBytes(testing::serialised(testing::syntheticWriter(40)));
    ASSERT_TRUE(db_.view.isOk()) << db_.view.message();
    for (std::uint32_t k = 0; k < neighbours_.size(); ++k) neighbours_[k] = {3 * k + 1, 300 + 40 * k};
  }
  const DatabaseView& view() const { return *db_.view; }
  // Entry `index` alone, placed in the camera as the tracker places a blend.
  HandPose placedEntry(std::uint32_t index) const {
    return placeInCamera(BlendedEstimate{view().pose(index), view().geometry(index)}, crop_, camera_,
                         view().metadata().referenceDepthMm);
  }

  testing::OpenedDatabase db_;
  std::array<Neighbour, kBlendNeighbours> neighbours_{};
  CameraIntrinsics camera_;
  Crop crop_{40.0f, 440.0f, 60.0f};  // far off the optical axis: the turn onto its ray is ~30°
};

TEST_F(BlendStageTest, WithoutAPreviousPoseItIsEquation41Exactly) {
  BlendStage stage(defaultIkCovariances(), 1.0);
  const BlendedEstimate got = stage.blend(view(), neighbours_, crop_, camera_, std::nullopt);
  const BlendedEstimate want = blendNeighbours(view(), neighbours_);
  EXPECT_EQ(got.pose, want.pose);
  EXPECT_EQ(got.geometry.cropHalfSize, want.geometry.cropHalfSize);
  std::array<float, kBlendNeighbours> w{};
  blendWeights(neighbours_, w);
  ASSERT_EQ(stage.weights().size(), w.size());
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(stage.weights()[i], w[i]);
  // Gain 0 ignores the previous pose.
  BlendStage off(defaultIkCovariances(), 0.0);
  EXPECT_EQ(off.blend(view(), neighbours_, crop_, camera_, placedEntry(neighbours_[6].index)).pose, want.pose);
}

TEST_F(BlendStageTest, TheNeighbourThatAgreesWithThePreviousPoseInTheCameraWins) {
  BlendStage stage(defaultIkCovariances(), 1.0);
  std::array<float, kBlendNeighbours> eq41{};
  blendWeights(neighbours_, eq41);
  constexpr std::size_t j = 6;  // a far neighbour: its Eq. 4.1 weight is small
  const HandPose previous = placedEntry(neighbours_[j].index);
  const BlendedEstimate got = stage.blend(view(), neighbours_, crop_, camera_, previous);
  const std::span<const float> w = stage.weights();
  EXPECT_EQ(std::max_element(w.begin(), w.end()) - w.begin(), static_cast<std::ptrdiff_t>(j));
  EXPECT_GT(w[j], 0.9f);
  EXPECT_LT(eq41[j], 0.1f);
  // The blend (placed) lands on q_h's rotation and fingers, where Eq. 4.1's does not.
  const HandPose placed = placeInCamera(got, crop_, camera_, view().metadata().referenceDepthMm);
  const HandPose plain = placeInCamera(blendNeighbours(view(), neighbours_), crop_, camera_,
                                       view().metadata().referenceDepthMm);
  const float near = poseRotation(placed).angularDistance(poseRotation(previous));
  EXPECT_LT(near, 0.1f);
  EXPECT_LT(near, 0.3f * poseRotation(plain).angularDistance(poseRotation(previous)));
  EXPECT_LT((placed.tail<20>() - previous.tail<20>()).norm(), 0.3f * (plain.tail<20>() - previous.tail<20>()).norm());
}

TEST_F(BlendStageTest, ComparesInTheCameraFrameNotTheDatabaseFrame) {
  // Two entries with the same fingers: entry 1's database rotation is entry 0's turned onto the
  // crop's ray. q_h is entry 0 placed in the camera, so in the camera frame entry 0 agrees with
  // it and entry 1 is turned ~30° further; compared in the database frame it would be the other
  // way round.
  const Eigen::Quaternionf toRay = cropRayRotation(crop_, camera_);
  DatabaseWriter writer(testing::testMetadata());
  DatabaseEntry e0 = testing::syntheticEntry(5), e1 = e0;
  setPoseRotation(e1.pose, (toRay * poseRotation(e0.pose)).normalized());
  ASSERT_TRUE(writer.add(e0).isOk());
  ASSERT_TRUE(writer.add(e1).isOk());
  const testing::OpenedDatabase two = testing::openBytes(testing::serialised(writer));
  ASSERT_TRUE(two.view.isOk()) << two.view.message();
  const HandPose previous = placeInCamera(BlendedEstimate{two.view->pose(0), two.view->geometry(0)}, crop_,
                                          camera_, two.view->metadata().referenceDepthMm);
  ASSERT_GT(toRay.angularDistance(Eigen::Quaternionf::Identity()), 0.45f);
  const std::array<Neighbour, 2> both = {{{0, 300}, {1, 300}}};  // equal Eq. 4.1 weights
  BlendStage stage(defaultIkCovariances(), 1.0);
  stage.blend(*two.view, both, crop_, camera_, previous);
  EXPECT_GT(stage.weights()[0], 0.95f);
  EXPECT_LT(stage.weights()[1], 0.05f);
}

TEST_F(BlendStageTest, AllocatesNothing) {
  BlendStage stage(defaultIkCovariances(), 1.0);
  const HandPose previous = placedEntry(neighbours_[2].index);
  const long before = testing::allocationCount();
  const BlendedEstimate e = stage.blend(view(), neighbours_, crop_, camera_, previous);
  EXPECT_EQ(testing::allocationCount() - before, 0);
  EXPECT_TRUE(e.pose.allFinite());
}

}  // namespace
}  // namespace chromocap::tracking
