// Two cameras against one, end to end (§8.2.1): the simulator's stereo rig -> StereoTracker
// (two full single-view pipelines, fused prior, two-view IK) -> wrist depth against ground
// truth, on the database the CLI built for this run.
#include "test_session.h"
#include "sequence.h"
#include "session.h"
#include "sim/stereo_simulator.h"
#include "stereo_run.h"

#include "chromocap/profile.h"
#include "chromocap/stereo_rig.h"
#include "chromocap/stereo_tracker.h"
#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <optional>

namespace chromocap {
namespace {

class StereoEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { testing::openTestSession(session_); }
  static void TearDownTestSuite() { delete session_; }

  static std::unique_ptr<StereoTracker> makeTracker(bool compensate = true,
                                                    std::optional<StereoCamera> rig = std::nullopt) {
    eval::Session& s = *session_;
    StereoTrackerConfig config;
    config.view = s.tracker->config();
    config.covariances = config.view.ikCovariances;
    config.compensateOffset = compensate;
    auto t = StereoTracker::create(config, s.database.view(), s.model, s.colours, s.garment,
                                   s.tracker->camera(), rig ? *rig : convergentStereoRig(s.tracker->camera()));
    EXPECT_TRUE(t) << t.message();
    return t ? std::move(t.value()) : nullptr;
  }

  static eval::StereoSequenceMetrics run(StereoTracker& t, const char* name, double offsetMs, int frames) {
    eval::Session& s = *session_;
    Result<poses::Sequence> seq = poses::Sequence::make(name, frames, 1);
    EXPECT_TRUE(seq) << seq.message();
    sim::SimulationConfig config;
    config.camera = s.tracker->camera();
    sim::StereoFrameSimulator simulator(s.model, s.garment, config, t.rig(), offsetMs * 1e-3);
    eval::StereoSequenceRunner runner(s.model, s.garment);
    return runner.run(t, simulator, *seq, {}).metrics;
  }
  static eval::Session* session_;
};
eval::Session* StereoEndToEnd::session_ = nullptr;

// The target of issue 11: two cameras put the wrist's absolute depth within 2 cm, and below one
// camera's error on the same frames. (Not on every sequence: on jiggle and open-close one
// camera's crop-size depth happens to be as good, docs/RESULTS.md "Two cameras".) Until
// session 9 this also asked for half of one camera's error; the IK's silhouette term then
// halved one camera's own error on these alphabet frames (14.6 -> 7.0 mm) while two cameras'
// stayed (4.3 -> 4.1 mm), so what two cameras add is now asked as "less", with the 2 cm target.
TEST_F(StereoEndToEnd, TwoCamerasGiveASmallerWristDepthErrorThanOne) {
  std::unique_ptr<StereoTracker> t = makeTracker();
  ASSERT_TRUE(t);
  for (const char* name : {"medley", "alphabet"}) {
    const eval::StereoSequenceMetrics m = run(*t, name, 0.0, 30);
    std::printf("%s: wrist depth error %.1f mm with one camera, %.1f mm with two; joint error %.1f / %.1f mm\n",
                name, m.mono.wristDepthMm, m.stereo.wristDepthMm, m.mono.jointMm, m.stereo.jointMm);
    EXPECT_GE(m.compared, 27) << name;
    EXPECT_LT(m.stereo.wristDepthMm, 20.0) << name;
    EXPECT_LT(m.stereo.wristDepthMm, m.mono.wristDepthMm) << name;
    EXPECT_LT(m.stereo.jointMm, m.mono.jointMm + 2.0) << name;  // the articulation is not made worse
  }
}

// §6.1.2: 30 ms apart, the lag keeps two cameras within the target and ahead of one.
TEST_F(StereoEndToEnd, ThirtyMillisecondsApartTheLagKeepsTheDepth) {
  std::unique_ptr<StereoTracker> t = makeTracker();
  ASSERT_TRUE(t);
  const eval::StereoSequenceMetrics m = run(*t, "medley", 30.0, 30);
  std::printf("medley +30 ms: wrist depth error %.1f mm with one camera, %.1f mm with two\n",
              m.mono.wristDepthMm, m.stereo.wristDepthMm);
  EXPECT_LT(m.stereo.wristDepthMm, 20.0);
  EXPECT_LT(m.stereo.wristDepthMm, m.mono.wristDepthMm);
}

// A rig as a calibration profile gives it: camera 2 with its own intrinsics and distortion,
// 300 mm to the right and turned 23 degrees inward (profile.h's camera2 / distortion2 / stereo).
TEST_F(StereoEndToEnd, AProfilesRigWithItsOwnSecondCameraFixesDepthToo) {
  const char* text =
      "chromocap-profile 1\n"
      "camera width 640 height 480 fx 600 fy 600 cx 319.5 cy 239.5\n"
      "distortion k1 0 k2 0 p1 0 p2 0 k3 0\n"
      "camera2 width 640 height 480 fx 610 fy 608 cx 318 cy 242\n"
      "distortion2 k1 -0.12 k2 0.08 p1 0 p2 0 k3 0\n"
      "stereo rotation 0.9191450300180579 0 0.3939192985791677 0 1 0 -0.3939192985791677 0 "
      "0.9191450300180579 translation -275.74 0 118.18 rms 0.4\n"
      "end\n";
  const Result<CalibrationProfile> profile = parseProfile(text, "rig.profile");
  ASSERT_TRUE(profile) << profile.message();
  const Result<StereoCamera> rig = stereoRigFromProfile(*profile, "rig.profile");
  ASSERT_TRUE(rig) << rig.message();
  std::unique_ptr<StereoTracker> t = makeTracker(true, *rig);
  ASSERT_TRUE(t);
  const eval::StereoSequenceMetrics m = run(*t, "medley", 15.0, 30);
  std::printf("profile rig, medley +15 ms: wrist depth error %.1f mm with one camera, %.1f mm with two\n",
              m.mono.wristDepthMm, m.stereo.wristDepthMm);
  EXPECT_EQ(m.secondFound, m.frames);
  EXPECT_LT(m.stereo.wristDepthMm, 0.5 * m.mono.wristDepthMm);
  EXPECT_LT(m.stereo.wristDepthMm, 20.0);
}

TEST_F(StereoEndToEnd, TrackingAPairAllocatesNothing) {
  eval::Session& s = *session_;
  std::unique_ptr<StereoTracker> t = makeTracker();
  ASSERT_TRUE(t);
  Result<poses::Sequence> seq = poses::Sequence::make("medley", 6, 1);
  ASSERT_TRUE(seq);
  sim::SimulationConfig config;
  config.camera = s.tracker->camera();
  sim::StereoFrameSimulator simulator(s.model, s.garment, config, t->rig(), 0.015);
  std::vector<sim::StereoSimulatedFrame> pairs;
  for (int i = 0; i < 6; ++i) pairs.push_back(simulator.render(*seq, i));
  long allocations = 0;
  for (int i = 0; i < 6; ++i) {
    const auto ts = static_cast<std::uint64_t>(i) * 33'333'333u;
    const Frame a{pairs[static_cast<std::size_t>(i)].first.image.view(), static_cast<std::uint64_t>(i), ts};
    const Frame b{pairs[static_cast<std::size_t>(i)].second.image.view(), static_cast<std::uint64_t>(i), ts + 15'000'000u};
    const long before = testing::allocationCount();
    const TrackedPose p = t->track(a, b, 15'000'000);
    if (i > 0) allocations += testing::allocationCount() - before;
    EXPECT_TRUE(p.found) << i;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(t->diagnostics().used[1]);
  EXPECT_GT(t->diagnostics().lag.norm(), 0.0);  // two answers before: the lag is in use
}

}  // namespace
}  // namespace chromocap
