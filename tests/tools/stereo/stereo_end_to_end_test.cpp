// Two cameras against one, end to end (§8.2.1): the simulator's stereo rig -> StereoTracker
// (two full single-view pipelines, fused prior, two-view IK) -> wrist depth against ground
// truth, on the database the CLI built for this run.
#include "sequence.h"
#include "session.h"
#include "sim/stereo_simulator.h"
#include "stereo_run.h"

#include "chromocap/stereo_rig.h"
#include "chromocap/stereo_tracker.h"
#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

namespace chromocap {
namespace {

class StereoEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    eval::SessionOptions options;
    const char* path = std::getenv("CHROMOCAP_TEST_DB");
    options.database = path ? path : "";
    auto opened = eval::openSession(options);
    ASSERT_TRUE(opened) << opened.message();
    session_ = std::move(opened.value()).release();
  }
  static void TearDownTestSuite() { delete session_; }

  static std::unique_ptr<StereoTracker> makeTracker(bool compensate = true) {
    eval::Session& s = *session_;
    StereoTrackerConfig config;
    config.view = s.tracker->config();
    config.covariances = config.view.ikCovariances;
    config.compensateOffset = compensate;
    auto t = StereoTracker::create(config, s.database.view(), s.model, s.colours, s.garment,
                                   s.tracker->camera(), convergentStereoRig(s.tracker->camera()));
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

// The target of issue 11: two cameras put the wrist's absolute depth within 2 cm, and well
// below one camera's error on the same frames. (Not on every sequence: on jiggle and open-close
// one camera's crop-size depth happens to be as good, docs/RESULTS.md "Two cameras".)
TEST_F(StereoEndToEnd, TwoCamerasGiveASmallerWristDepthErrorThanOne) {
  std::unique_ptr<StereoTracker> t = makeTracker();
  ASSERT_TRUE(t);
  for (const char* name : {"medley", "alphabet"}) {
    const eval::StereoSequenceMetrics m = run(*t, name, 0.0, 30);
    std::printf("%s: wrist depth error %.1f mm with one camera, %.1f mm with two; joint error %.1f / %.1f mm\n",
                name, m.mono.wristDepthMm, m.stereo.wristDepthMm, m.mono.jointMm, m.stereo.jointMm);
    EXPECT_GE(m.compared, 27) << name;
    EXPECT_LT(m.stereo.wristDepthMm, 20.0) << name;
    EXPECT_LT(m.stereo.wristDepthMm, 0.5 * m.mono.wristDepthMm) << name;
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
