// Two hands (issue 11): the left glove's database (the CTest fixture of this folder) and the
// right glove's (built by the CLI with --hand right and deploy/garments/glove20-right.garment),
// tracked together by the MultiHandTracker on simulated two-hand sequences.
#include "assets.h"
#include "sequence_run.h"
#include "sim_source.h"
#include "two_hand_run.h"
#include "two_hand_session.h"

#include "chromocap/platform/output/can_messages.h"
#include "chromocap/platform/output/pose_json.h"
#include "chromocap/platform/output/pose_report_codec.h"
#include "allocation_counter.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

namespace chromocap {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

class TwoHands : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    eval::TwoHandSessionOptions options;
    options.first.database = env("CHROMOCAP_TEST_DB");
    options.secondDatabase = env("CHROMOCAP_TEST_DB_RIGHT");
    auto opened = eval::openTwoHandSession(options);
    ASSERT_TRUE(opened) << opened.message();
    session_ = std::move(opened.value()).release();
  }
  static void TearDownTestSuite() { delete session_; }

  static sim::TwoHandSimulator simulator() {
    eval::TwoHandSession& s = *session_;
    return sim::TwoHandSimulator({sim::SimulatedHand{&s.model(0), s.garment(0)}, sim::SimulatedHand{&s.model(1), s.garment(1)}},
                                 sim::SimulationConfig{});
  }
  static eval::TwoHandRun run(const std::string& name, int frames) {
    eval::TwoHandSession& s = *session_;
    auto seq = poses::TwoHandSequence::make(name, frames, 1);
    EXPECT_TRUE(seq) << seq.message();
    sim::TwoHandSimulator sim = simulator();
    return eval::runTwoHands(*s.tracker, sim, *seq, {&s.model(0), &s.model(1)}, {});
  }
  static eval::TwoHandSession* session_;
};
eval::TwoHandSession* TwoHands::session_ = nullptr;

TEST_F(TwoHands, TheSessionHasALeftAndARightHand) {
  EXPECT_EQ(session_->model(0).side(), HandSide::kLeft);
  EXPECT_EQ(session_->model(1).side(), HandSide::kRight);
  EXPECT_NE(session_->garment(0).patchColour, session_->garment(1).patchColour);
}

// The simulator's ground truth: each hand's pixels are its own, and the nearer hand hides the
// farther one where they overlap (crossing: the left hand is nearer).
TEST_F(TwoHands, TheSimulatorRendersBothHandsWithTheNearerInFront) {
  auto seq = poses::TwoHandSequence::make("crossing", 120, 1);
  ASSERT_TRUE(seq) << seq.message();
  sim::TwoHandSimulator sim = simulator();
  const sim::TwoHandFrame apart = sim.render(*seq, 0);
  const sim::TwoHandFrame crossed = sim.render(*seq, 30);  // x = 0: the hands on top of each other
  const auto pixels = [](const sim::GroundTruth& t) {
    int n = 0;
    for (int y = 0; y < t.patchIds.height(); ++y)
      for (int x = 0; x < t.patchIds.width(); ++x) n += t.patchIds.at(x, y) != kBackground;
    return n;
  };
  EXPECT_GT(pixels(apart.truth[0]), 2000);
  EXPECT_GT(pixels(apart.truth[1]), 2000);
  EXPECT_GT(pixels(crossed.truth[0]), 2000);
  EXPECT_LT(pixels(crossed.truth[1]), pixels(apart.truth[1]) / 2);  // mostly hidden behind the left hand
  for (int y = 0; y < crossed.truth[0].patchIds.height(); ++y)
    for (int x = 0; x < crossed.truth[0].patchIds.width(); ++x)
      ASSERT_FALSE(crossed.truth[0].patchIds.at(x, y) != kBackground && crossed.truth[1].patchIds.at(x, y) != kBackground);
}

TEST_F(TwoHands, TouchingHandsComeWithinAFewPixels) {
  auto seq = poses::TwoHandSequence::make("touching", 90, 1);
  ASSERT_TRUE(seq) << seq.message();
  sim::TwoHandSimulator sim = simulator();
  const sim::TwoHandFrame f = sim.render(*seq, 45);
  const auto& a = f.truth[0].patchIds;
  const auto& b = f.truth[1].patchIds;
  bool touching = false;
  for (int y = 1; y < a.height() - 1 && !touching; ++y)
    for (int x = 1; x < a.width() - 1 && !touching; ++x)
      if (a.at(x, y) != kBackground)
        for (int d = -2; d <= 2; ++d) touching = touching || b.at(std::clamp(x + d, 0, a.width() - 1), y) != kBackground;
  EXPECT_TRUE(touching);
}

// Identity through the crossing: each tracked hand nearer its own truth in >= 95% of the
// frames it is found, and found in most frames.
TEST_F(TwoHands, KeepsEachHandsIdentityThroughACrossing) {
  const eval::TwoHandRun r = run("crossing", 120);
  for (int h = 0; h < 2; ++h) {
    SCOPED_TRACE("hand " + std::to_string(h));
    const auto& m = r.metrics.hands[static_cast<std::size_t>(h)];
    EXPECT_GE(m.found, 80) << "of " << m.frames;
    EXPECT_GE(r.metrics.identityRate(h), 0.95) << r.metrics.identityKept[static_cast<std::size_t>(h)] << " of " << m.found;
  }
}

// Touching (thumb and index fingers in contact for a third of the sequence) is harder than
// crossing: the two gloves are one blob of glove colours (docs/TWO_HANDS.md has the numbers).
// Each tracker sees the other glove hidden in the boxes' overlap (multi_hand_tracker.h, step 1),
// so both stay on their own glove while touching: the 2-D joints within a few pixels, as apart
// (without the overlap hidden, 21-23 px on these databases).
TEST_F(TwoHands, KeepsIdentityWhenTheHandsTouch) {
  const eval::TwoHandRun r = run("touching", 90);
  for (int h = 0; h < 2; ++h) {
    SCOPED_TRACE("hand " + std::to_string(h));
    const auto& m = r.metrics.hands[static_cast<std::size_t>(h)];
    EXPECT_GE(r.metrics.identityRate(h), 0.95);
    EXPECT_GE(m.found, 80) << "of " << m.frames;
    EXPECT_LT(m.keypointErrorPx, 5.0);
  }
}

// Apart, each hand is tracked about as well as alone: the left hand's error on its own motion,
// rendered alone with the one-hand tracker, against the same motion beside the right hand.
TEST_F(TwoHands, JointErrorApartIsWithinReasonOfOneHand) {
  const eval::TwoHandRun two = run("apart", 90);
  auto seq = poses::TwoHandSequence::make("apart", 90, 1);
  ASSERT_TRUE(seq);
  // The left hand's own motion as a one-hand sequence.
  struct LeftOnly {
    const poses::TwoHandSequence* s;
    HandPose at(double t) const { return s->at(t)[0]; }
    float fps() const { return s->fps(); }
  } left{&*seq};
  eval::Session& one = *session_->first;
  one.tracker->reset();
  sim::FrameSimulator sim(one.model, one.garment, sim::SimulationConfig{});
  std::vector<float> errors;
  for (int i = 0; i < 90; ++i) {
    const sim::SimulatedFrame f = sim.render(left, i);
    const TrackedPose p = one.tracker->track(Frame{f.image.view(), static_cast<std::uint64_t>(i), 0});
    if (p.found) errors.push_back(eval::rootRelativeJointError(p.joints3, f.truth.joints3));
  }
  ASSERT_GT(errors.size(), 60u);
  double alone = 0;
  for (float e : errors) alone += e;
  alone /= static_cast<double>(errors.size());
  for (int h = 0; h < 2; ++h) {
    const auto& m = two.metrics.hands[static_cast<std::size_t>(h)];
    EXPECT_GE(m.found, 80) << "hand " << h;
    EXPECT_LT(m.jointErrorMm, 1.5 * alone + 3.0) << "hand " << h << "; the left hand alone: " << alone << " mm";
    EXPECT_LT(m.jointErrorMm, m.meanPoseErrorMm) << "hand " << h;
  }
}

// Through the crossing each hand is tracked about as well as apart: the hand in front is tracked
// first and sees the other glove hidden at its pose render, the hand behind is reported lost
// while hidden rather than tracked onto the front glove (multi_hand_tracker.h, steps 1-2).
// Before that, the front hand was 45-190 mm off at the crossings (26 mm mean over 90 frames).
TEST_F(TwoHands, CrossingHandsAreTrackedAboutAsWellAsApart) {
  const eval::TwoHandRun apart = run("apart", 90);
  const eval::TwoHandRun crossing = run("crossing", 90);
  for (int h = 0; h < 2; ++h) {
    SCOPED_TRACE("hand " + std::to_string(h));
    const auto& a = apart.metrics.hands[static_cast<std::size_t>(h)];
    const auto& c = crossing.metrics.hands[static_cast<std::size_t>(h)];
    EXPECT_LT(c.jointErrorMm, 1.5 * a.jointErrorMm + 5.0) << "apart: " << a.jointErrorMm << " mm";
    EXPECT_LT(c.jointErrorMm, 20.0);
  }
}

TEST_F(TwoHands, TheYokeAndTrackballMotionsAreTrackedWithBothIdentities) {
  for (const char* name : {"yoke", "trackball"}) {
    const eval::TwoHandRun r = run(name, 90);
    for (int h = 0; h < 2; ++h) {
      SCOPED_TRACE(std::string(name) + " hand " + std::to_string(h));
      EXPECT_GE(r.metrics.hands[static_cast<std::size_t>(h)].found, 70);
      EXPECT_GE(r.metrics.identityRate(h), 0.95);
    }
  }
}

TEST_F(TwoHands, TrackingTwoHandsAllocatesNothingPerFrame) {
  eval::TwoHandSession& s = *session_;
  auto seq = poses::TwoHandSequence::make("crossing", 40, 1);
  ASSERT_TRUE(seq);
  sim::TwoHandSimulator sim = simulator();
  std::vector<sim::TwoHandFrame> frames;
  for (int i = 0; i < 40; ++i) frames.push_back(sim.render(*seq, i));
  s.tracker->reset();
  std::array<TrackedPose, 2> out;
  for (int i = 0; i < 5; ++i) s.tracker->track(Frame{frames[static_cast<std::size_t>(i)].image.view(), static_cast<std::uint64_t>(i), 0}, out);
  const long before = testing::allocationCount();
  for (int i = 5; i < 40; ++i) s.tracker->track(Frame{frames[static_cast<std::size_t>(i)].image.view(), static_cast<std::uint64_t>(i), 0}, out);
  EXPECT_EQ(testing::allocationCount(), before);
}

// A frame with only the right glove: the colouring decides, the left hand's tracker does not
// keep it (it yields, or never locks on).
TEST_F(TwoHands, ALoneRightGloveIsTheRightHand) {
  eval::TwoHandSession& s = *session_;
  auto seq = poses::TwoHandSequence::make("apart", 30, 1);
  ASSERT_TRUE(seq);
  sim::TwoHandSimulator sim = simulator();
  // The challenge (multi_hand_tracker.h, on by default): the lost right hand looks at every
  // glove. Without it the left hand's tracker, which searches first, would keep this glove.
  MultiHandConfig config;
  ASSERT_GT(config.challengeInterval, 0);
  const HandSetup hands[2] = {{&s.first->database.view(), &s.first->model, &s.first->garment},
                              {&s.secondDatabase.view(), &s.secondModel, &s.secondGarment}};
  auto made = MultiHandTracker::create(s.tracker->tracker(0).config(), config, hands, s.first->colours,
                                       s.tracker->tracker(0).camera());
  ASSERT_TRUE(made) << made.message();
  MultiHandTracker& tracker = **made;
  int rightFound = 0, leftFound = 0;
  for (int i = 0; i < 30; ++i) {
    std::array<HandPose, 2> q = seq->at(i / 30.0);
    q[0][dof::kTx] += 5000.0f;  // the left hand far out of view
    const sim::TwoHandFrame f = sim.renderExposure({}, q, i, i / 30.0);
    std::array<TrackedPose, 2> out;
    tracker.track(Frame{f.image.view(), static_cast<std::uint64_t>(i), 0}, out);
    rightFound += out[1].found;
    leftFound += out[0].found;
  }
  EXPECT_GE(rightFound, 25);
  EXPECT_LE(leftFound, 3);
}

TEST_F(TwoHands, EveryOutputCarriesTheHandId) {
  const eval::TwoHandRun r = run("apart", 10);
  const TrackedPose& right = r.poses.back()[1];
  ASSERT_EQ(right.hand, HandSide::kRight);
  ASSERT_TRUE(right.found);
  EXPECT_EQ(r.poses.back()[0].hand, HandSide::kLeft);
  EXPECT_EQ(nlohmann::json::parse(platform::formatPoseJson(right)).at("hand").get<int>(), 1);
  EXPECT_EQ(platform::hid::packPoseReport(right, 0).hand, 1);
  std::array<platform::can::Frame, platform::can::kClassicFramesPerPose> frames;
  platform::can::packClassic(right, {}, platform::can::kDefaultBaseId, frames);
  EXPECT_EQ(frames[0].id, platform::can::kDefaultBaseId + platform::can::kHandIdStride);
}

TEST_F(TwoHands, CreateNamesWhatIsWrong) {
  eval::TwoHandSession& s = *session_;
  const TrackerConfig& tc = s.tracker->tracker(0).config();
  const CameraIntrinsics& cam = s.tracker->tracker(0).camera();
  // The right model on the left database.
  const HandSetup wrongSide[1] = {{&s.first->database.view(), &s.secondModel, &s.first->garment}};
  auto a = MultiHandTracker::create(tc, {}, wrongSide, s.first->colours, cam);
  ASSERT_FALSE(a);
  EXPECT_NE(a.message().find("rendered for the left hand, the model is the right hand"), std::string::npos) << a.message();
  const HandSetup twoLeft[2] = {{&s.first->database.view(), &s.first->model, &s.first->garment},
                                {&s.first->database.view(), &s.first->model, &s.first->garment}};
  auto b = MultiHandTracker::create(tc, {}, twoLeft, s.first->colours, cam);
  ASSERT_FALSE(b);
  EXPECT_NE(b.message().find("both left hands"), std::string::npos) << b.message();
  MultiHandConfig bad;
  bad.duplicateOverlap = 0.0f;
  EXPECT_NE(bad.validate().message().find("MultiHandConfig.duplicateOverlap"), std::string::npos);
  bad = {};
  bad.occludedConfidence = 1.5f;
  EXPECT_NE(bad.validate().message().find("MultiHandConfig.occludedConfidence"), std::string::npos);
  bad = {};
  bad.overlapSlackPx = 40;
  EXPECT_NE(bad.validate().message().find("MultiHandConfig.overlapSlackPx"), std::string::npos);
  bad = {};
  bad.challengeInterval = -1;
  EXPECT_NE(bad.validate().message().find("MultiHandConfig.challengeInterval"), std::string::npos);
  auto none = MultiHandTracker::create(tc, {}, std::span<const HandSetup>(), s.first->colours, cam);
  ASSERT_FALSE(none);
  EXPECT_NE(none.message().find("1..2 hands (got 0)"), std::string::npos) << none.message();
}

TEST(TwoHandSession, RefusesTwoDatabasesOfOneSideAndGarmentsThatCannotBeToldApart) {
  eval::TwoHandSessionOptions options;
  options.first.database = env("CHROMOCAP_TEST_DB");
  options.secondDatabase = env("CHROMOCAP_TEST_DB");
  options.secondGarment = eval::defaultGarmentPath();
  auto same = eval::openTwoHandSession(options);
  ASSERT_FALSE(same);
  EXPECT_NE(same.message().find("cannot be told apart"), std::string::npos) << same.message();
  options.secondGarment.clear();  // glove20-right: the left database's colouring differs
  auto wrong = eval::openTwoHandSession(options);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.message().find("patch colours differ"), std::string::npos) << wrong.message();
  options.secondDatabase.clear();
  auto none = eval::openTwoHandSession(options);
  ASSERT_FALSE(none);
  EXPECT_NE(none.message().find("--db2"), std::string::npos) << none.message();
}

}  // namespace
}  // namespace chromocap
