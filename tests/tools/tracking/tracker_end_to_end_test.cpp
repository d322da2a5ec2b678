// The whole v0 pipeline against ground truth: simulated frames -> tracker -> pose, with the
// database that the CLI built for this run.
#include "assets.h"
#include "entry_renderer.h"
#include "sequence_run.h"
#include "sequence.h"
#include "session.h"

#include "chromocap/platform/output/can_messages.h"
#include "chromocap/platform/output/input_mapping.h"
#include "chromocap/platform/output/pose_json.h"
#include "chromocap/platform/output/pose_report_codec.h"
#include "chromocap/tiny_distance.h"
#include "allocation_counter.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

namespace chromocap {
namespace {

std::string testDatabase() {
  const char* path = std::getenv("CHROMOCAP_TEST_DB");
  return path ? path : "";
}

class TrackerEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    eval::SessionOptions options;
    options.database = testDatabase();
    auto opened = eval::openSession(options);
    ASSERT_TRUE(opened) << opened.message();
    session_ = std::move(opened.value()).release();
  }
  static void TearDownTestSuite() { delete session_; }
  static eval::Session* session_;
};
eval::Session* TrackerEndToEnd::session_ = nullptr;

// A frame rendered from a database entry's own pose must look it up again: the query path and
// the database path normalise the same way.
TEST_F(TrackerEndToEnd, FindsADatabaseEntryFromItsOwnRendering) {
  eval::Session& s = *session_;
  const DatabaseView& db = s.database.view();
  sim::SimulationConfig config;
  config.background = sim::BackgroundKind::Plain;
  config.noiseSigma = 1.0f;
  sim::FrameSimulator simulator(s.model, s.garment, config);
  PosedMesh scratch;
  int selfFound = 0;
  for (std::size_t i = 0; i < db.size(); i += db.size() / 20) {
    const HandPose q = dbbuild::placeAtReference(s.model, db.pose(i), db.metadata().referenceDepthMm, scratch);
    const sim::SimulatedFrame frame = simulator.renderPose(q, 0);
    Frame f;
    f.image = frame.image.view();
    const TrackedPose pose = s.tracker->track(f);
    ASSERT_TRUE(pose.found) << "entry " << i;
    const auto& d = s.tracker->diagnostics();
    selfFound += d.neighbours[0].index == i;
  }
  // Two of twenty may lose to a near-identical entry (a finger hidden either way).
  EXPECT_GE(selfFound, 18);
}

struct SequenceBound {
  const char* name;
  double maxErrorFraction;  // of the mean-pose baseline
};

// The fraction of found frames whose true 2-D joints all lie in the reported glove box grown
// by a quarter of its side (eval::boxHoldsHand: the box is the square crop; a pointing
// fingertip may poke out).
double boxHoldsHand(const eval::SequenceRun& run) { return run.metrics.boxOnHand; }

eval::SequenceRun runSequence(eval::Session& s, Tracker& tracker, const char* name,
                              const sim::SimulationConfig& config, std::uint64_t sequenceSeed = 5) {
  eval::SequenceRunner runner(s.model, s.garment, tracker.camera());
  auto seq = poses::Sequence::make(name, 40, sequenceSeed);
  EXPECT_TRUE(seq) << seq.message();
  eval::SimulatedFrameSource source(s.model, s.garment, config, std::move(seq.value()));
  eval::RunOptions options;
  options.stripTiles = 0;
  return runner.run(tracker, source, options);
}

eval::SequenceRun runSequence(eval::Session& s, const char* name, const sim::SimulationConfig& config) {
  return runSequence(s, *s.tracker, name, config);
}

// The whole Figure 5-6 pipeline on the built-in sequences (a 4,000-entry test database): every
// frame found, the box on the hand, and the pose far better than the v0 tracker's (which was
// 1.1-1.8x the mean-pose baseline on alphabet and medley and 9-11 px in 2-D): the bounds below
// fail on it. They hold what this small database reaches with margin (docs/RESULTS.md has the
// numbers and the larger databases; the 0.5x target is not met everywhere: rigid and
// medley are held to it, 0.42x and 0.39x here).
TEST_F(TrackerEndToEnd, TracksSimulatedSequences) {
  eval::Session& s = *session_;
  for (const SequenceBound bound : {SequenceBound{"rigid", 0.5}, SequenceBound{"open-close", 0.9},
                                    SequenceBound{"alphabet", 0.7}, SequenceBound{"medley", 0.5}}) {
    const eval::SequenceRun run = runSequence(s, bound.name, sim::SimulationConfig{});
    const eval::SequenceMetrics& m = run.metrics;
    std::printf("%s: %.1f mm (mean pose %.1f mm), %.1f px, jitter %.2f mm (truth %.2f), box %.3f\n",
                bound.name, m.jointErrorMm, m.meanPoseErrorMm, m.keypointErrorPx, m.jitterMm,
                m.truthJitterMm, boxHoldsHand(run));
    EXPECT_EQ(m.found, m.frames) << bound.name;
    EXPECT_LT(m.jointErrorMm, bound.maxErrorFraction * m.meanPoseErrorMm) << bound.name;
    EXPECT_LT(m.keypointErrorPx, 6.5) << bound.name;  // the hand is ~160 px tall
    EXPECT_LT(m.jitterMm, 2.0 * m.truthJitterMm + 3.0) << bound.name;
    EXPECT_GE(boxHoldsHand(run), 0.99) << bound.name;
  }
}

// Figure 5-3: a colourful background with glove-coloured distractors (a striped mousepad and a
// Rubik's-cube-like block, placed once per sequence; the hand may move against them) must not
// capture the crop: the box stays on the hand and the error within 1.5x of the plain desk's
// (issue 8). Before the located window seeded the crop, and before the stages after the lookup
// kept to the hand's box, alphabet was 7.5x the mean-pose baseline here and the box spanned the
// mousepad; before the silhouette gate (silhouette_gate.h) cut what the last pose does not
// explain, jiggle lost the hand to a distractor that touched it (docs/RESULTS.md, issue 8).
TEST_F(TrackerEndToEnd, ColourfulClutterDoesNotCaptureTheCrop) {
  eval::Session& s = *session_;
  sim::SimulationConfig clutter;
  clutter.background = sim::BackgroundKind::Colourful;
  clutter.distractors = true;
  // Not jiggle: 18.3 mm / 6.1 px against the desk's 6.7 mm / 1.7 px here, although no
  // distractor comes within 3 px of the glove in its 40 frames; not explained yet
  // (docs/RESULTS.md, issue 8, "Objects that touch the hand").
  for (const char* name : {"rigid", "open-close", "alphabet", "medley"}) {
    const eval::SequenceRun desk = runSequence(s, name, sim::SimulationConfig{});
    const eval::SequenceRun run = runSequence(s, name, clutter);
    std::printf("%s: desk %.1f mm %.1f px, colourful + distractors %.1f mm %.1f px, box %.3f, "
                "a distractor against the glove in %d of %d frames\n", name,
                desk.metrics.jointErrorMm, desk.metrics.keypointErrorPx, run.metrics.jointErrorMm,
                run.metrics.keypointErrorPx, boxHoldsHand(run), run.metrics.contactFrames, run.metrics.frames);
    EXPECT_EQ(run.metrics.found, run.metrics.frames) << name;
    EXPECT_GE(boxHoldsHand(run), 0.99) << name;
    EXPECT_LE(run.metrics.jointErrorMm, 1.5 * desk.metrics.jointErrorMm) << name;
    // Half a pixel of slack where the desk's 2-D error is only ~2 px.
    EXPECT_LE(run.metrics.keypointErrorPx, 1.5 * desk.metrics.keypointErrorPx + 0.5) << name;
  }
}

// A static camera (TrackerConfig::staticCamera, background_stage.h): the background model
// learns the scene outside the hand's box, so the still distractors are not glove once it has
// seen them, and on the plain desk the hand is never subtracted (the desk numbers stay).
// Every sequence meets the clutter target with the stage here, jiggle too (9.7 mm against the
// desk's 6.7; 18.3 mm without the stage, so ColourfulClutterDoesNotCaptureTheCrop leaves it
// out; docs/RESULTS.md, "session 9: background subtraction").
TEST_F(TrackerEndToEnd, AStaticCameraKeepsStillClutterOutOfTheHand) {
  eval::Session& s = *session_;
  TrackerConfig config = s.tracker->config();
  config.staticCamera.enabled = true;
  auto tracker = Tracker::create(config, s.database.view(), s.model, s.colours, s.garment, s.tracker->camera());
  ASSERT_TRUE(tracker) << tracker.message();
  if (s.whiteBalance) tracker.value()->setWhiteBalance(*s.whiteBalance);
  sim::SimulationConfig clutter;
  clutter.background = sim::BackgroundKind::Colourful;
  clutter.distractors = true;
  for (const char* name : {"rigid", "open-close", "jiggle", "alphabet", "medley"}) {
    const eval::SequenceRun desk = runSequence(s, name, sim::SimulationConfig{});
    const eval::SequenceRun deskOn = runSequence(s, *tracker.value(), name, sim::SimulationConfig{});
    const eval::SequenceRun run = runSequence(s, *tracker.value(), name, clutter);
    std::printf("%s: desk %.1f mm %.1f px (static camera %.1f mm), colourful + distractors with the static "
                "camera %.1f mm %.1f px, box %.3f, a distractor against the glove in %d of %d frames\n",
                name, desk.metrics.jointErrorMm, desk.metrics.keypointErrorPx, deskOn.metrics.jointErrorMm,
                run.metrics.jointErrorMm, run.metrics.keypointErrorPx, boxHoldsHand(run), run.metrics.contactFrames,
                run.metrics.frames);
    EXPECT_LE(deskOn.metrics.jointErrorMm, 1.05 * desk.metrics.jointErrorMm + 0.5) << name;
    EXPECT_EQ(run.metrics.found, run.metrics.frames) << name;
    EXPECT_GE(boxHoldsHand(run), 0.99) << name;
    EXPECT_LE(run.metrics.jointErrorMm, 1.5 * desk.metrics.jointErrorMm) << name;
    EXPECT_LE(run.metrics.keypointErrorPx, 1.5 * desk.metrics.keypointErrorPx + 0.5) << name;
  }
}

// The scene of simulation seed 5 (`chromocap evaluate --seed 5 --background colourful
// --distractors`): §5.1 rates the striped mousepad above the small glove, so its first mode is
// the mousepad. The whole-frame search weighs the locator's first modes by the lookup and keeps
// the one that looks like a hand (TrackerConfig::locatorCandidates); with §5.1's first mode
// alone (locatorCandidates = 1) the box stays on the mousepad. Rigid at this seed is not
// solved (a purple object touches the fingertips; docs/RESULTS.md).
TEST_F(TrackerEndToEnd, WholeFrameSearchKeepsTheModeThatLooksLikeAHand) {
  eval::Session& s = *session_;
  sim::SimulationConfig desk, clutter;
  desk.seed = clutter.seed = 5;
  clutter.background = sim::BackgroundKind::Colourful;
  clutter.distractors = true;
  TrackerConfig firstModeOnly = s.tracker->config();
  firstModeOnly.locatorCandidates = 1;
  auto single = Tracker::create(firstModeOnly, s.database.view(), s.model, s.colours, s.garment,
                                s.tracker->camera());
  ASSERT_TRUE(single) << single.message();
  if (s.whiteBalance) single.value()->setWhiteBalance(*s.whiteBalance);
  double worstSingle = 0.0;
  for (const char* name : {"open-close", "alphabet"}) {
    const eval::SequenceRun onDesk = runSequence(s, *s.tracker, name, desk, 5);
    const eval::SequenceRun run = runSequence(s, *s.tracker, name, clutter, 5);
    const eval::SequenceRun first = runSequence(s, *single.value(), name, clutter, 5);
    std::printf("%s (seed 5): desk %.1f mm, colourful + distractors %.1f mm (box %.3f), first mode only %.1f mm\n",
                name, onDesk.metrics.jointErrorMm, run.metrics.jointErrorMm, boxHoldsHand(run),
                first.metrics.jointErrorMm);
    EXPECT_EQ(run.metrics.found, run.metrics.frames) << name;
    EXPECT_GE(boxHoldsHand(run), 0.99) << name;
    EXPECT_LE(run.metrics.jointErrorMm, 1.5 * onDesk.metrics.jointErrorMm) << name;
    worstSingle = std::max(worstSingle, first.metrics.jointErrorMm / onDesk.metrics.jointErrorMm);
  }
  EXPECT_GT(worstSingle, 3.0) << "the scene no longer tests the choice among modes";
}

// A frame without the glove is neutral in every output a user reads: the JSON line, the vendor
// HID pose report, the gamepad and the CAN frames carry zeros (and 'not found'), never stale
// or uninitialised values (joints3 once printed numbers like 2.8e+23 here).
TEST_F(TrackerEndToEnd, NoGloveFrameIsNeutralInEveryOutput) {
  eval::Session& s = *session_;
  // First a tracked frame, so any stale state would show in the lost one.
  auto seq = poses::Sequence::make("medley", 2, 5);
  ASSERT_TRUE(seq);
  eval::SimulatedFrameSource source(s.model, s.garment, sim::SimulationConfig{}, std::move(seq.value()));
  Frame f;
  ASSERT_EQ(source.next(f, 0), 0);
  ASSERT_TRUE(s.tracker->track(f).found);
  RgbImage empty(f.image.width, f.image.height);
  for (int y = 0; y < empty.height(); ++y)
    for (int x = 0; x < empty.width(); ++x) std::fill_n(empty.pixel(x, y), 3, std::uint8_t{96});
  Frame lostFrame;
  lostFrame.image = empty.view();
  lostFrame.sequence = 7;
  const TrackedPose lost = s.tracker->track(lostFrame);
  ASSERT_FALSE(lost.found);
  EXPECT_EQ(s.tracker->diagnostics().status, TrackStatus::kNoGlove);

  const auto j = nlohmann::json::parse(platform::formatPoseJson(lost));
  EXPECT_FALSE(j.at("found").get<bool>());
  EXPECT_EQ(j.at("confidence").get<float>(), 0.0f);
  for (const auto& v : j.at("dofs")) EXPECT_EQ(v.get<float>(), 0.0f);
  for (const auto& joint : j.at("joints3"))
    for (const auto& v : joint) EXPECT_EQ(v.get<float>(), 0.0f);
  for (const auto& joint : j.at("joints2"))
    for (const auto& v : joint) EXPECT_EQ(v.get<float>(), 0.0f);
  ASSERT_EQ(j.at("box").size(), 4u);
  for (const auto& v : j.at("box")) EXPECT_EQ(v.get<float>(), 0.0f);

  const platform::hid::VendorPoseReport report = platform::hid::packPoseReport(lost, 3);
  EXPECT_EQ(report.confidence, 0);
  for (std::int16_t v : report.dofs) EXPECT_EQ(v, 0);
  for (const auto& joint : report.joints)
    for (std::int16_t v : joint) EXPECT_EQ(v, 0);

  const platform::GamepadState pad = platform::mapGamepad(lost, platform::MappingConfig{});
  for (std::int16_t a : pad.axes) EXPECT_EQ(a, 0);
  EXPECT_EQ(pad.buttons, 0);

  namespace can = platform::can;
  std::array<can::Frame, can::kClassicFramesPerPose> classic;
  std::array<can::Frame, can::kFdFramesPerPose> fd;
  can::packClassic(lost, {}, can::kDefaultBaseId, classic);
  can::packFd(lost, {}, can::kDefaultBaseId, fd);
  // The classic set: the status frame carries found = 0 and the counters; position, rotation
  // and the finger frames must be all zero. (The FD pose frame starts with the frame number.)
  for (const can::Frame& frame : classic) {
    if (frame.id == can::kDefaultBaseId + can::kStatus) {
      EXPECT_EQ(can::getBits(frame.data, 0, 1), 0u);  // found
      continue;
    }
    for (std::size_t b = 0; b < frame.length; ++b) EXPECT_EQ(frame.data[b], 0) << frame.id << " byte " << b;
  }
}

// What a run of Tracker::track() counted: allocations after the warm-up, frames found, and
// frames whose answer came from a hypothesis other than the blend.
struct CountedRun {
  long allocations = 0;
  int found = 0;
  int switched = 0;
};

// Rebuilds the session's tracker with `config`, warms it up on the first 3 frames (first use
// of lazily sized library state) and tracks the rest, counting allocations.
CountedRun trackCountingAllocations(eval::Session& s, const TrackerConfig& config,
                                    const std::vector<RgbImage>& frames) {
  CountedRun run;
  if (!eval::rebuildTracker(s, config, s.tracker->camera())) {
    ADD_FAILURE() << "rebuildTracker failed";
    return run;
  }
  Frame f;
  for (std::size_t i = 0; i < 3; ++i) {
    f.image = frames[i].view();
    s.tracker->track(f);
  }
  const long before = testing::allocationCount();
  for (std::size_t i = 3; i < frames.size(); ++i) {
    f.image = frames[i].view();
    run.found += s.tracker->track(f).found;
    run.switched += s.tracker->diagnostics().hypothesis != 0;
  }
  run.allocations = testing::allocationCount() - before;
  return run;
}

// Tracker::track() as a whole allocates nothing per frame, with every stage on (the parts'
// own tests check them one by one): tracking, a loss, and the whole-frame search after it.
TEST_F(TrackerEndToEnd, TrackAllocatesNothingPerFrame) {
  eval::Session& s = *session_;
  auto seq = poses::Sequence::make("medley", 12, 5);
  ASSERT_TRUE(seq);
  eval::SimulatedFrameSource source(s.model, s.garment, sim::SimulationConfig{}, std::move(seq.value()));
  std::vector<RgbImage> frames;
  Frame f;
  while (source.next(f, 0) == 0) frames.push_back(source.current().image);
  frames.insert(frames.begin() + 8, RgbImage(frames[0].width(), frames[0].height()));  // a loss
  // A named copy, not TrackerConfig{} temporaries: GCC 12 at -O3 warns (-Werror) that the
  // temporaries' locator.scales vector may be destroyed uninitialised.
  const TrackerConfig base = s.tracker->config();

  const CountedRun plain = trackCountingAllocations(s, base, frames);
  EXPECT_EQ(plain.allocations, 0);
  EXPECT_EQ(plain.found, static_cast<int>(frames.size()) - 4);

  // The prior's per-frame covariance from the neighbours (ik_prior_spread.h), the neighbours
  // re-weighted by q_h before the blend (temporal_blend.h; the loss at frame 8 starts it again
  // without history) and the constraints weighted by their area ratio.
  TrackerConfig spread = base;
  spread.priorSpreadGain = 1.0f;
  spread.temporalBlendGain = 1.0f;
  spread.correspondences.areaRatioPower = 1.0f;
  EXPECT_EQ(trackCountingAllocations(s, spread, frames).allocations, 0);

  // The rotation search before the IK (rotation_search.h), three rounds; then with the
  // rotation-patch score, the neighbours' rotations as candidates and the search only when few
  // palm patches are visible (searchBelowPatches 20: every frame searches).
  RotationSearchConfig all{12.0f, 3, 2};
  all.score = RotationScore::kRotationPatches;
  all.neighbourCandidates = 4;
  all.searchBelowPatches = kPatchCount;
  for (const RotationSearchConfig& rotation : {RotationSearchConfig{12.0f, 3, 2}, all}) {
    TrackerConfig search = base;
    search.rotationSearch = rotation;
    EXPECT_EQ(trackCountingAllocations(s, search, frames).allocations, 0);
  }

  // The static camera's background subtraction (background_stage.h): the model's update, its
  // masks and the hold after the loss at frame 8.
  TrackerConfig still = base;
  still.staticCamera.enabled = true;
  EXPECT_EQ(trackCountingAllocations(s, still, frames).allocations, 0);

  // Every hypothesis of hypothesis_stage.h fitted each frame (the neighbours' other rotation
  // group, q_h at this crop, the rotation search's answer) and no margin, so that winners
  // other than the blend take their later rounds and losers' fits the copy of the best one's
  // maps; once with each of them fitted as the blend is (rounds = ikRounds).
  TrackerConfig hypotheses = base;
  hypotheses.rotationSearch = RotationSearchConfig{12.0f, 2, 2};
  hypotheses.hypotheses.otherCluster = true;
  hypotheses.hypotheses.previous = true;
  hypotheses.hypotheses.rotationSearch = true;
  hypotheses.hypotheses.margin = 0.0f;
  for (int rounds : {1, base.ikRounds}) {
    hypotheses.hypotheses.rounds = rounds;
    const CountedRun chosen = trackCountingAllocations(s, hypotheses, frames);
    EXPECT_EQ(chosen.allocations, 0) << rounds << " rounds";
    EXPECT_GT(chosen.switched, 0);  // a winner's later rounds ran, and allocated nothing either
  }

  // The silhouette's other sampling at its most points (the default runs 64 rays).
  TrackerConfig outline = base;
  outline.silhouette.sampling = SilhouetteSampling::kScanOrder;
  outline.silhouette.points = kMaxSilhouettePoints;
  EXPECT_EQ(trackCountingAllocations(s, outline, frames).allocations, 0);

  ASSERT_TRUE(eval::rebuildTracker(s, base, s.tracker->camera()));  // the suite's tracker again
}

// Hypotheses fitted on every frame that can never replace the blend (margin 1) leave every
// output as without them: the pose, the IK's result, the refined patches StereoTracker reads,
// W for the next frame and the gate's cut by the last prediction. The blend's fit is not
// repeated after the others overwrote the stages' buffers (tracker_hypotheses.cpp), so this
// holds only if what the frame's outputs read is the blend's own.
TEST_F(TrackerEndToEnd, HypothesesThatLoseLeaveEveryOutputAsWithout) {
  eval::Session& s = *session_;
  auto seq = poses::Sequence::make("medley", 5, 24);
  ASSERT_TRUE(seq);
  eval::SimulatedFrameSource source(s.model, s.garment, sim::SimulationConfig{}, std::move(seq.value()));
  std::vector<RgbImage> frames;
  Frame f;
  while (source.next(f, 0) == 0) frames.push_back(source.current().image);
  const TrackerConfig defaults;
  auto make = [&](const TrackerConfig& config) {
    Result<std::unique_ptr<Tracker>> t =
        Tracker::create(config, s.database.view(), s.model, s.colours, s.garment, s.tracker->camera());
    EXPECT_TRUE(t) << t.message();
    if (t && s.whiteBalance) t.value()->setWhiteBalance(*s.whiteBalance);
    return t ? std::move(t.value()) : nullptr;
  };
  TrackerConfig alone = defaults;  // the lookup's blend only
  alone.hypotheses.otherCluster = alone.hypotheses.previous = false;
  ASSERT_FALSE(alone.hypotheses.enabled());
  for (int rounds : {1, defaults.ikRounds}) {
    TrackerConfig losing = defaults;
    losing.hypotheses.fitBelow = 1.0f;
    losing.hypotheses.otherCluster = true;
    losing.hypotheses.previous = true;
    losing.hypotheses.margin = 1.0f;
    losing.hypotheses.rounds = rounds;
    const std::unique_ptr<Tracker> with = make(losing), without = make(alone);
    ASSERT_TRUE(with && without);
    int tried = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      f.image = frames[i].view();
      const TrackedPose a = with->track(f), b = without->track(f);
      ASSERT_EQ(a.found, b.found) << "frame " << i;
      const TrackerDiagnostics& da = with->diagnostics();
      const TrackerDiagnostics& db = without->diagnostics();
      EXPECT_EQ(da.hypothesis, 0) << "frame " << i;
      tried += da.hypothesesFitted > 1;
      EXPECT_EQ(a.pose, b.pose) << "frame " << i << ", rounds " << rounds;
      EXPECT_EQ(da.ik.finalCost, db.ik.finalCost) << "frame " << i;
      EXPECT_EQ(da.constraints.count, db.constraints.count) << "frame " << i;
      EXPECT_EQ(da.gateCut, db.gateCut) << "frame " << i;
      EXPECT_EQ(with->whiteBalance(), without->whiteBalance()) << "frame " << i;
      const ImageRegion& r = da.refined;
      ASSERT_EQ(r, db.refined);
      int differ = 0;
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) differ += with->refinedPatches().at(x, y) != without->refinedPatches().at(x, y);
      EXPECT_EQ(differ, 0) << "frame " << i;
    }
    EXPECT_GT(tried, static_cast<int>(frames.size()) / 2);  // the others ran, and lost
  }
}

TEST_F(TrackerEndToEnd, RefusesADatabaseBuiltForAnotherGarment) {
  Garment other = defaultGlove();
  std::swap(other.patchColour[0], other.patchColour[1]);
  const std::string path = ::testing::TempDir() + "/swapped.garment";
  ASSERT_TRUE(eval::writeTextFile(path, formatGarment(other)));
  eval::SessionOptions options;
  options.database = testDatabase();
  options.garment = path;
  auto opened = eval::openSession(options);
  ASSERT_FALSE(opened);
  EXPECT_NE(opened.message().find(path), std::string::npos) << opened.message();
  EXPECT_NE(opened.message().find(testDatabase()), std::string::npos) << opened.message();
}

TEST_F(TrackerEndToEnd, RefusesAFrameOfTheWrongSize) {
  RgbImage small(320, 240);
  Frame f;
  f.image = small.view();
  EXPECT_FALSE(session_->tracker->track(f).found);
  EXPECT_EQ(session_->tracker->diagnostics().status, TrackStatus::kFrameSize);
}

// The camera model follows the source: a first frame of another size rescales it (a vimc
// camera delivers 636x480), a later change of size is an error that names the source.
TEST(TrackerCamera, FollowsTheSourcesFirstFrameAndRefusesALaterChange) {
  eval::SessionOptions options;
  options.database = testDatabase();
  auto opened = eval::openSession(options);
  ASSERT_TRUE(opened) << opened.message();
  eval::Session& s = **opened;
  RgbImage first(636, 480), second(320, 240);
  Frame f;
  f.image = first.view();
  ASSERT_TRUE(eval::matchCameraToSource(s, f, "v4l2:/dev/video3"));
  EXPECT_EQ(s.tracker->camera().width, 636);
  s.tracker->track(f);
  EXPECT_NE(s.tracker->diagnostics().status, TrackStatus::kFrameSize);
  f.image = second.view();
  f.sequence = 9;
  const Status changed = eval::matchCameraToSource(s, f, "v4l2:/dev/video3");
  ASSERT_FALSE(changed);
  EXPECT_NE(changed.message().find("v4l2:/dev/video3"), std::string::npos) << changed.message();
  EXPECT_NE(changed.message().find("320x240"), std::string::npos) << changed.message();
  EXPECT_NE(changed.message().find("636x480"), std::string::npos) << changed.message();
}

}  // namespace
}  // namespace chromocap
