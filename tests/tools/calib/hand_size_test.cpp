// §6.1.1 automatic hand size on simulated frames: a 190 mm database, hands of 180, 215 and 250 mm
// lying flat 10 mm above a known desk; the size chosen from the twelve must be within one step
// (120 / 11 = 10.9 mm) of the truth.
#include "flat_hand_scene.h"
#include "hand_size.h"
#include "session.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace chromocap {
namespace {

std::string testDatabase() {
  const char* path = std::getenv("CHROMOCAP_TEST_DB");
  return path ? path : "";
}

TEST(HandSize, TwelveCandidatesSpan170To290) {
  const std::vector<float> sizes = calib::handSizeCandidates({});
  ASSERT_EQ(sizes.size(), 12u);
  EXPECT_FLOAT_EQ(sizes.front(), 170.0f);
  EXPECT_FLOAT_EQ(sizes.back(), 290.0f);
  EXPECT_NEAR(sizes[1] - sizes[0], 120.0f / 11.0f, 1e-4f);
  calib::HandSizeSearch bad;
  bad.sizes = 1;
  EXPECT_NE(bad.validate().message().find("sizes"), std::string::npos);
}

TEST(HandSize, TheSceneHasThePalm10MmAboveTheDesk) {
  const HandModel model = HandModel::create(250.0f);
  const DeskPlane desk = testing::flatHandDesk();
  Joints3 joints;
  model.forwardKinematics(testing::flatHandPose(model, desk), joints);
  EXPECT_NEAR(calib::palmHeightMm(joints, desk), 10.0, 1e-3);
  // Fingertips lie in the palm's plane (flat hand, palm parallel to the desk).
  EXPECT_NEAR(desk.height(joints[12].cast<double>()), 10.0, 2.0);
}

class HandSizeOnSimulatedFrames : public ::testing::TestWithParam<float> {};

TEST_P(HandSizeOnSimulatedFrames, PicksTheSizeWithinOneStep) {
  const float truth = GetParam();
  eval::SessionOptions options;
  options.database = testDatabase();
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(options);
  ASSERT_TRUE(session) << session.message();
  eval::Session& s = **session;
  ASSERT_EQ(s.database.view().metadata().handLengthMm, 190.0f);
  const std::vector<RgbImage> frames = testing::flatHandFrames(truth, s.garment, 6);

  calib::HandSizeTracking tracking;
  tracking.database = &s.database.view();
  tracking.garment = &s.garment;
  tracking.colours = &s.colours;
  tracking.camera = s.tracker->camera();
  tracking.config = s.tracker->config();
  Result<calib::HandSizeEstimate> estimate =
      calib::estimateHandSize(frames, "flat-hand", testing::flatHandDesk(), tracking);
  ASSERT_TRUE(estimate) << estimate.message();
  for (const calib::HandSizeTrial& t : estimate->trials)
    std::printf("true %.0f  model %6.1f  found %d  palm height %7.1f mm  spread %5.1f  tracker's own %7.1f\n",
                static_cast<double>(truth), static_cast<double>(t.lengthMm), t.framesFound, t.palmHeightMm, t.spreadMm,
                t.trackerHeightMm);
  EXPECT_LE(std::abs(estimate->lengthMm - truth), 120.0f / 11.0f + 0.01f) << "chose " << estimate->lengthMm;
  // A larger model is placed farther, so the height falls with the size (the search's premise).
  const auto& t = estimate->trials;
  EXPECT_GT(t.front().palmHeightMm, t.back().palmHeightMm + 50.0);
}

INSTANTIATE_TEST_SUITE_P(TrueLengths, HandSizeOnSimulatedFrames, ::testing::Values(180.0f, 215.0f, 250.0f));

// Tracker::create accepts a model of another length than the database's and places it k times
// farther (place_in_camera.h); the lookup, and so the articulation and orientation, are the same.
TEST(HandSize, ThePlacementScalesWithTheModelLength) {
  eval::SessionOptions options;
  options.database = testDatabase();
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(options);
  ASSERT_TRUE(session) << session.message();
  eval::Session& s = **session;
  const std::vector<RgbImage> frames = testing::flatHandFrames(190.0f, s.garment, 1);
  const Frame frame{frames[0].view(), 0, 0};
  std::array<HandPose, 2> priors;
  const std::array<float, 2> lengths = {190.0f, 285.0f};
  for (std::size_t i = 0; i < 2; ++i) {
    const HandModel model = HandModel::create(lengths[i]);
    Result<std::unique_ptr<Tracker>> tracker =
        Tracker::create(s.tracker->config(), s.database.view(), model, s.colours, s.garment, s.tracker->camera());
    ASSERT_TRUE(tracker) << tracker.message();
    ASSERT_TRUE((*tracker)->track(frame).found);
    priors[i] = (*tracker)->diagnostics().prior;
  }
  for (int d = dof::kTx; d <= dof::kTz; ++d) EXPECT_NEAR(priors[1][d], 1.5f * priors[0][d], 1e-3f * std::abs(priors[1][d]) + 1e-3f);
  EXPECT_TRUE(priors[1].tail<kDofCount - 3>().isApprox(priors[0].tail<kDofCount - 3>(), 1e-5f));
  // Past a factor of two the database no longer stands for the hand: refused, naming both.
  const HandModel tiny = HandModel::create(90.0f);
  Result<std::unique_ptr<Tracker>> refused =
      Tracker::create(s.tracker->config(), s.database.view(), tiny, s.colours, s.garment, s.tracker->camera());
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.message().find("factor of 2"), std::string::npos) << refused.message();
  EXPECT_NE(refused.message().find("90.0"), std::string::npos) << refused.message();
}

TEST(HandSize, NoGloveInTheFramesIsAnErrorNamingTheSource) {
  eval::SessionOptions options;
  options.database = testDatabase();
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(options);
  ASSERT_TRUE(session) << session.message();
  eval::Session& s = **session;
  std::vector<RgbImage> empty(3, RgbImage(640, 480));
  calib::HandSizeTracking tracking{&s.database.view(), &s.garment, &s.colours, s.tracker->camera(),
                                   s.tracker->config(), std::nullopt};
  Result<calib::HandSizeEstimate> estimate = calib::estimateHandSize(empty, "folder:blank", testing::flatHandDesk(), tracking);
  ASSERT_FALSE(estimate);
  EXPECT_NE(estimate.message().find("folder:blank"), std::string::npos) << estimate.message();
  EXPECT_NE(estimate.message().find("fewer than half"), std::string::npos) << estimate.message();
}

}  // namespace
}  // namespace chromocap
