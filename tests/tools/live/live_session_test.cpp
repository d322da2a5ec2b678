// eval::LiveSession in each mode (issue 11): after the first frame (pair), track() allocates
// nothing, on frames of the mode's own simulated sources (live_sim_sources.h).
#include "live_session.h"
#include "live_sim_sources.h"
#include "running_median.h"
#include "stereo_config.h"

#include "../../support/allocation_counter.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace chromocap {
namespace {

using testing::env;

RgbImage copyOf(const RgbImageView& view) {
  RgbImage image(view.width, view.height);
  for (int y = 0; y < view.height; ++y) std::memcpy(image.pixel(0, y), view.row(y), static_cast<std::size_t>(3 * view.width));
  return image;
}

struct Captured {
  std::array<RgbImage, 2> images;
  std::array<std::uint64_t, 2> stamps{};
  std::uint64_t sequence = 0;
};

// Opens the session, renders `frames` frames (pairs) of `sequence` from its simulated sources,
// tracks them and returns the allocations of every track() after the first.
long allocationsAfterTheFirst(const eval::LiveOptions& options, const std::string& sequence, int frames,
                              eval::LiveMode expected, int& found) {
  Result<std::unique_ptr<eval::LiveSession>> live = eval::openLiveSession(options);
  EXPECT_TRUE(live) << live.message();
  if (!live) return -1;
  eval::LiveSession& s = **live;
  EXPECT_EQ(s.mode(), expected);
  eval::SimSourceOptions o;
  o.sequence = sequence;
  o.frames = frames;
  o.offsetMs = s.views() == 2 ? 15.0 : 0.0;
  Result<std::array<std::unique_ptr<FrameSource>, 2>> sources = eval::openSimulatedSources(s.scene(), o);
  EXPECT_TRUE(sources) << sources.message();
  if (!sources) return -1;
  std::vector<Captured> captured(static_cast<std::size_t>(frames));
  for (Captured& c : captured)
    for (int v = 0; v < s.views(); ++v) {
      Frame f;
      EXPECT_EQ((*sources)[static_cast<std::size_t>(v)]->next(f, 100), 0);
      c.images[static_cast<std::size_t>(v)] = copyOf(f.image);
      c.stamps[static_cast<std::size_t>(v)] = f.timestampNs;
      c.sequence = f.sequence;
    }
  const std::string names[2] = {"camera 1", "camera 2"};
  eval::LivePoses poses;
  long allocations = 0;
  found = 0;
  for (std::size_t i = 0; i < captured.size(); ++i) {
    const Captured& c = captured[i];
    const std::array<Frame, 2> views = {Frame{c.images[0].view(), c.sequence, c.stamps[0]},
                                        Frame{c.images[1].view(), c.sequence, c.stamps[1]}};
    const auto offset = static_cast<std::int64_t>(c.stamps[1]) - static_cast<std::int64_t>(c.stamps[0]);
    const long before = testing::allocationCount();
    const Status st = s.track(std::span<const Frame>(views.data(), static_cast<std::size_t>(s.views())),
                              s.views() == 2 ? offset : 0, std::span<const std::string>(names, 2), poses);
    if (i > 0) allocations += testing::allocationCount() - before;
    EXPECT_TRUE(st) << st.message();
    found += poses.isBody ? poses.body.found : poses.hand[0].found;
  }
  return allocations;
}

eval::LiveOptions gloveOptions() {
  eval::LiveOptions o;
  o.session.database = env("CHROMOCAP_TEST_DB");
  o.simulatedSources = true;
  return o;
}

// The shirt in two simulated cameras.
eval::LiveOptions bodyOptions() {
  eval::LiveOptions o;
  o.session.database = env("CHROMOCAP_TEST_BODY_DB");
  o.session.garment = testing::garmentPath("shirt20.garment");
  o.secondSource = true;
  o.simulatedSources = true;
  return o;
}

TEST(LiveSession, OneGloveTracksWithoutAllocating) {
  int found = 0;
  EXPECT_EQ(allocationsAfterTheFirst(gloveOptions(), "medley", 5, eval::LiveMode::kOneHand, found), 0);
  EXPECT_GE(found, 4);
}

TEST(LiveSession, TwoGlovesTrackWithoutAllocating) {
  eval::LiveOptions o = gloveOptions();
  o.database2 = env("CHROMOCAP_TEST_DB_RIGHT");
  int found = 0;
  EXPECT_EQ(allocationsAfterTheFirst(o, "apart", 5, eval::LiveMode::kTwoHands, found), 0);
  EXPECT_GE(found, 4);
}

TEST(LiveSession, OneGloveInTwoCamerasTracksWithoutAllocating) {
  eval::LiveOptions o = gloveOptions();
  o.secondSource = true;
  int found = 0;
  EXPECT_EQ(allocationsAfterTheFirst(o, "medley", 5, eval::LiveMode::kStereoHand, found), 0);
  EXPECT_GE(found, 4);
}

TEST(LiveSession, TheBodyTracksWithoutAllocatingAfterTheFirstPair) {
  const eval::LiveOptions o = bodyOptions();
  int found = 0;
  EXPECT_EQ(allocationsAfterTheFirst(o, "reach", 5, eval::LiveMode::kBody, found), 0);
  EXPECT_GE(found, 4);
}

// `chromocap evaluate --stereo` and the live stereo mode build their StereoTracker from the same
// function: each view gets the session's TrackerConfig, the two-view solve its IK settings.
TEST(LiveSession, TheStereoConfigComesFromTheSessionsTrackerConfig) {
  TrackerConfig view;
  view.neighbours = 7;
  view.ik.iterations = 9;
  view.ik.maxStepHalvings = 4;
  view.ikCovariances.constraint(0, 0) = 6.25;
  view.ikCovariances.prior(2, 2) = 1234.0;
  view.ikCovariances.temporal(5, 5) = 0.5;
  const StereoTrackerConfig c = eval::stereoConfigFrom(view, 3, false);
  EXPECT_EQ(c.view.neighbours, 7);
  EXPECT_EQ(c.view.ik.iterations, 9);
  EXPECT_EQ(c.ik.iterations, 9);
  EXPECT_EQ(c.ik.maxStepHalvings, 4);
  EXPECT_EQ(c.covariances.constraint, view.ikCovariances.constraint);
  EXPECT_EQ(c.covariances.prior, view.ikCovariances.prior);
  EXPECT_EQ(c.covariances.temporal, view.ikCovariances.temporal);
  EXPECT_EQ(c.rounds, 3);
  EXPECT_FALSE(c.compensateOffset);
  const StereoTrackerConfig defaults;
  EXPECT_EQ(c.temporal, defaults.temporal);
  EXPECT_EQ(c.maxOffsetNs, defaults.maxOffsetNs);
  EXPECT_TRUE(c.validate()) << c.validate().message();
}

// The modes built for a camera size check the first frame of each view against it, naming the
// source: here camera 2's half-size frame in the two-camera hand mode.
TEST(LiveSession, AFrameOfAnotherSizeThanTheCameraModelIsRefusedNamingItsSource) {
  eval::LiveOptions o = gloveOptions();
  o.secondSource = true;
  Result<std::unique_ptr<eval::LiveSession>> live = eval::openLiveSession(o);
  ASSERT_TRUE(live) << live.message();
  const CameraIntrinsics camera = (*live)->scene().camera;
  RgbImage full(camera.width, camera.height), half(camera.width / 2, camera.height / 2);
  const std::array<Frame, 2> views = {Frame{full.view(), 7, 0}, Frame{half.view(), 7, 0}};
  const std::string names[2] = {"sim:one", "sim:two"};
  eval::LivePoses poses;
  const Status st = (*live)->track(views, 0, names, poses);
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("sim:two: frame 7 is " + std::to_string(camera.width / 2) + "x" +
                              std::to_string(camera.height / 2) + ", but the camera model is"),
            std::string::npos)
      << st.message();
}

TEST(LiveSession, TheRunningMedianKeepsTheLastNValues) {
  eval::RunningMedian<5> m;
  EXPECT_EQ(m.median(), 0.0);
  for (std::int64_t v : {10, -40, 30}) m.add(v);
  EXPECT_EQ(m.median(), 10.0);
  m.add(20);
  EXPECT_EQ(m.median(), 15.0);  // even count: the middle two
  for (std::int64_t v : {50, 60, 70}) m.add(v);  // the window: 30, 20, 50, 60, 70
  EXPECT_EQ(m.size(), 5u);
  EXPECT_EQ(m.median(), 50.0);
  m.clear();
  EXPECT_EQ(m.size(), 0u);
}

// Two free-running cameras drift apart: the body's view-1 lead follows the running median of
// the pairing's offsets (15 pairs), not the first pair's offset, and one pair delivered the
// other way round (-20 ms) does not throw it.
TEST(LiveSession, TheBodysViewOneLeadFollowsADriftingPairingOffset) {
  const eval::LiveOptions o = bodyOptions();
  Result<std::unique_ptr<eval::LiveSession>> live = eval::openLiveSession(o);
  ASSERT_TRUE(live) << live.message();
  eval::SimSourceOptions so;
  so.sequence = "reach";
  so.frames = 20;
  Result<std::array<std::unique_ptr<FrameSource>, 2>> sources = eval::openSimulatedSources((*live)->scene(), so);
  ASSERT_TRUE(sources) << sources.message();
  const std::string names[2] = {"camera 1", "camera 2"};
  eval::LivePoses poses;
  int found = 0;
  for (int i = 0; i < 20; ++i) {
    std::array<RgbImage, 2> images;
    std::uint64_t t0 = 0;
    for (int v = 0; v < 2; ++v) {
      Frame f;
      ASSERT_EQ((*sources)[static_cast<std::size_t>(v)]->next(f, 100), 0);
      images[static_cast<std::size_t>(v)] = copyOf(f.image);
      if (v == 0) t0 = f.timestampNs;
    }
    const std::int64_t offset = i == 6 ? -20'000'000 : i * 1'500'000;  // 0 .. 28.5 ms
    const std::array<Frame, 2> views = {Frame{images[0].view(), static_cast<std::uint64_t>(i), t0},
                                        Frame{images[1].view(), static_cast<std::uint64_t>(i),
                                              static_cast<std::uint64_t>(static_cast<std::int64_t>(t0) + offset)}};
    const Status st = (*live)->track(views, offset, names, poses);
    ASSERT_TRUE(st) << st.message();
    found += poses.body.found;
    if (i == 0) {
      EXPECT_FLOAT_EQ(poses.bodyView1Lead, 0.0f);
    } else if (i == 1) {
      EXPECT_NEAR(poses.bodyView1Lead, 0.75e-3 * 30, 1e-5);  // median of 0, 1.5 ms
    } else if (i == 6) {
      EXPECT_NEAR(poses.bodyView1Lead, 3e-3 * 30, 1e-5);  // of 0 .. 7.5 and -20 ms: 3 ms
    }
  }
  // The last 15: pairs 5..19, 7.5, -20, 10.5 .. 28.5 ms: the median is 18 ms, 0.54 periods
  // (the first pair's offset would give 0, the last pair's alone 0.855).
  EXPECT_NEAR(poses.bodyView1Lead, 18e-3 * 30, 1e-5);
  EXPECT_GE(found, 10);
}

TEST(LiveSession, ARealSecondCameraWithoutAProfileIsRefusedNamingTheKeys) {
  eval::LiveOptions o = gloveOptions();
  o.simulatedSources = false;
  o.secondSource = true;
  o.keys.source2 = "source2";
  o.keys.profile = "profile";
  Result<std::unique_ptr<eval::LiveSession>> live = eval::openLiveSession(o);
  ASSERT_FALSE(live);
  EXPECT_NE(live.message().find("source2: two cameras need their stereo extrinsics: give profile"), std::string::npos)
      << live.message();
}

}  // namespace
}  // namespace chromocap
