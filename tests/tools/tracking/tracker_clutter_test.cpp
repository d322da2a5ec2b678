// Issue 8's clutter failures that the simulator's scenes only sometimes stage, staged on
// purpose on the plain desk with the 4,000-entry test database: (a) a glove-coloured object
// that touches the hand from the first frame, when no pose yet gates the crop
// (core/src/tracker/touch_cut.h), and the gate's release, which replaces the track only by an
// answer the database matches better (Tracker::tryRelease).
#include "test_session.h"
#include "metrics.h"
#include "sequence.h"
#include "session.h"
#include "sim_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace chromocap {
namespace {

class TrackerClutter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { testing::openTestSession(session_); }
  static void TearDownTestSuite() { delete session_; }

  // A tracker of the session's settings with `edit` applied, starting clean.
  static std::unique_ptr<Tracker> tracker(void (*edit)(TrackerConfig&)) {
    TrackerConfig config = session_->tracker->config();
    edit(config);
    auto t = Tracker::create(config, session_->database.view(), session_->model, session_->colours,
                             session_->garment, session_->tracker->camera());
    EXPECT_TRUE(t) << t.message();
    if (!t) return nullptr;
    if (session_->whiteBalance) t.value()->setWhiteBalance(*session_->whiteBalance);
    return std::move(t.value());
  }
  static eval::Session* session_;
};
eval::Session* TrackerClutter::session_ = nullptr;

sim::SimulationConfig plainDesk() {
  sim::SimulationConfig c;
  c.background = sim::BackgroundKind::Plain;
  return c;
}

struct Box2 {
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
};
Box2 jointBox(const Joints2& j) {
  Box2 b;
  for (const Vec2f& p : j) {
    b.x0 = std::min(b.x0, p.x());
    b.y0 = std::min(b.y0, p.y());
    b.x1 = std::max(b.x1, p.x());
    b.y1 = std::max(b.y1, p.y());
  }
  return b;
}
bool boxContains(const GloveBox& b, float x, float y) {
  return x >= b.x && x < b.x + b.width && y >= b.y && y < b.y + b.height;
}

// (a): a disc of one of the glove's own colours (as the camera sees it on the glove) against
// the wrist, below the hand, from the first frame. Without the cut, the crop grows into it and
// the pose is fitted into that box; with it, the disc's component is removed because the
// database matches the crop without it better, and the pose is about as good as without the disc.
TEST_F(TrackerClutter, AnObjectTouchingTheHandFromTheFirstFrameIsCut) {
  eval::Session& s = *session_;
  int cutFrames = 0;
  double cleanError = 0, cutError = 0, keptError = 0;
  int seeds = 0;
  for (const char* name : {"rigid", "open-close", "medley"}) {
    auto seq = poses::Sequence::make(name, 1, 5);
    ASSERT_TRUE(seq) << seq.message();
    eval::SimulatedFrameSource source(s.model, s.garment, plainDesk(), std::move(seq.value()));
    Frame f;
    ASSERT_EQ(source.next(f, 0), 0);
    const Joints2& truth = source.current().truth.joints2;
    auto clean = tracker([](TrackerConfig&) {});
    const TrackedPose p0 = clean->track(f);
    ASSERT_TRUE(p0.found) << name;
    // The object's colour: the camera's RGB of a glove pixel of the colour classified nearest
    // the middle finger's MCP (a colour of the hand, not of its wrist edge).
    const Vec2f wrist = truth[0], mcp = truth[9];
    const ConstIdImageView ids = clean->classified();
    int bestD = 1 << 30, px = -1, py = -1;
    for (int y = 0; y < ids.height; ++y)
      for (int x = 0; x < ids.width; ++x) {
        if (ids.row(y)[x] == kBackground) continue;
        const int d = (x - static_cast<int>(mcp.x())) * (x - static_cast<int>(mcp.x())) +
                      (y - static_cast<int>(mcp.y())) * (y - static_cast<int>(mcp.y()));
        if (d < bestD) bestD = d, px = x, py = y;
      }
    ASSERT_GE(px, 0);
    const std::uint8_t* rgb = f.image.pixel(px, py);
    const Box2 hb = jointBox(truth);
    const float radius = 0.3f * std::max(hb.x1 - hb.x0, hb.y1 - hb.y0);
    const Vec2f away = (wrist - mcp).normalized();
    const Vec2f centre = wrist + 0.8f * radius * away;
    RgbImage painted(f.image.width, f.image.height);
    for (int y = 0; y < f.image.height; ++y)
      for (int x = 0; x < f.image.width; ++x) {
        const bool in = Vec2f(static_cast<float>(x) - centre.x(), static_cast<float>(y) - centre.y()).norm() < radius;
        std::copy_n(in ? rgb : f.image.pixel(x, y), 3, painted.pixel(x, y));
      }
    Frame touching = f;
    touching.image = painted.view();
    auto withCut = tracker([](TrackerConfig&) {});
    auto without = tracker([](TrackerConfig& c) { c.touchCut.candidates = 0; });
    const TrackedPose cut = withCut->track(touching);
    const TrackedPose kept = without->track(touching);
    ASSERT_TRUE(cut.found && kept.found) << name;
    const double e0 = eval::keypointError(p0.joints2, truth), e1 = eval::keypointError(cut.joints2, truth),
                 e2 = eval::keypointError(kept.joints2, truth);
    std::printf("%s: clean %.1f px; disc touching the wrist: cut %.1f px (%d px removed, disc centre %s the box), "
                "not cut %.1f px (centre %s the box)\n",
                name, e0, e1, withCut->diagnostics().touchCut,
                boxContains(cut.box, centre.x(), centre.y()) ? "in" : "outside", e2,
                boxContains(kept.box, centre.x(), centre.y()) ? "in" : "outside");
    cutFrames += withCut->diagnostics().touchCut > 0 && !boxContains(cut.box, centre.x(), centre.y());
    EXPECT_TRUE(boxContains(kept.box, centre.x(), centre.y())) << name << ": the scene no longer stages (a)";
    cleanError += e0;
    cutError += e1;
    keptError += e2;
    ++seeds;
  }
  EXPECT_EQ(cutFrames, seeds);
  EXPECT_LT(cutError, keptError);
  EXPECT_LE(cutError, 1.5 * cleanError + 1.0 * seeds);
}

struct TrialRun {
  int frames = 0, tried = 0, taken = 0, onHand = 0;
  double keypointPx = 0;
};

TrialRun trackDesk(eval::Session& s, Tracker& t, const char* name) {
  auto seq = poses::Sequence::make(name, 40, 5);
  EXPECT_TRUE(seq) << seq.message();
  eval::SimulatedFrameSource source(s.model, s.garment, sim::SimulationConfig{}, std::move(seq.value()));
  TrialRun run;
  Frame f;
  while (source.next(f, 0) == 0) {
    const TrackedPose p = t.track(f);
    const Joints2& truth = source.current().truth.joints2;
    ++run.frames;
    run.tried += t.diagnostics().releaseTried;
    run.taken += t.diagnostics().gateReleased;
    run.onHand += p.found && eval::boxHoldsHand(p.box, truth);
    if (p.found) run.keypointPx += eval::keypointError(p.joints2, truth);
  }
  run.keypointPx /= std::max(run.frames, 1);
  return run;
}

// A release is tried on every second frame here (every gated frame counts as poor), on a desk
// where the track is right. Session 7's release dropped the track each time and searched the
// whole frame without the gate; now the whole-frame answer replaces the gated track only when
// the database matches it better, so the track, its history and its accuracy stay.
TEST_F(TrackerClutter, AReleaseReplacesTheTrackOnlyForABetterMatch) {
  eval::Session& s = *session_;
  for (const char* name : {"rigid", "alphabet"}) {
    auto forced = tracker([](TrackerConfig& c) {
      c.gateReleaseConfidence = 1.0f;
      c.gateReleaseFrames = 1;
    });
    auto off = tracker([](TrackerConfig& c) { c.gateReleaseConfidence = 0.0f; });
    const TrialRun a = trackDesk(s, *forced, name), b = trackDesk(s, *off, name);
    std::printf("%s: releases tried in %d of %d frames, taken in %d; box on the hand %d / %d; 2-D %.2f px "
                "(release off: %.2f px, tried %d)\n",
                name, a.tried, a.frames, a.taken, a.onHand, b.onHand, a.keypointPx, b.keypointPx, b.tried);
    EXPECT_GE(a.tried, a.frames / 3) << name;
    EXPECT_EQ(b.tried, 0) << name;
    EXPECT_EQ(a.onHand, a.frames) << name;
    EXPECT_LE(a.keypointPx, 1.1 * b.keypointPx + 0.2) << name;
  }
}

}  // namespace
}  // namespace chromocap
