// End-to-end check of the §5.1 histogram locator on the photometric simulator: frames of every
// built-in sequence (tools/poses), on a desk and on the colourful background with the
// glove-coloured distractors (a Rubik's-cube-like block, a striped mousepad) and an occluder.
// The region the tracker would classify (classificationRegion with kDefaultRegionMargin) must
// hold every ground-truth joint of the hand (joints2) in at least 99% of frames. The raw
// window (x', y', s') is reported too: it sits on the glove's most colourful part (the palm
// and knuckles), so the fingers reach past it by design. The same holds when each frame is
// searched only around the previous frame's region (the tracker's case).
//
// CHROMOCAP_LOCATE_FRAMES sets the frames per sequence (default 60); CHROMOCAP_LOCATE_VERBOSE
// prints every frame (misses are always printed).
#include "sim/frame_simulator.h"

#include "chromocap/background_model.h"
#include "chromocap/histogram_locator.h"
#include "sequence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace chromocap {
namespace {

// The tracker's search region in the next frame: the last classification region (about 300 px)
// grown 1.5x, large enough for every scale.
constexpr float kSearchFactor = 1.5f;

const HandModel& model() {
  static const HandModel m = HandModel::create();
  return m;
}

bool holdsJoints(const ImageRegion& r, const Joints2& joints) {
  return std::all_of(joints.begin(), joints.end(), [&](const Vec2f& j) {
    return j.x() >= static_cast<float>(r.x0) - 0.5f && j.x() <= static_cast<float>(r.x1) - 0.5f &&
           j.y() >= static_cast<float>(r.y0) - 0.5f && j.y() <= static_cast<float>(r.y1) - 0.5f;
  });
}

struct Rates {
  int frames = 0, found = 0, inWindow = 0, inRegion = 0;
  float minUniformity = 1.0f;
  int trackedInRegion = 0;  // searching around the previous frame's region only
  double trackSeconds = 0.0;
  double locateSeconds = 0.0;
};

int framesPerSequence() {
  const char* n = std::getenv("CHROMOCAP_LOCATE_FRAMES");
  return n != nullptr && std::atoi(n) > 0 ? std::atoi(n) : 60;
}

void printFrame(const char* label, const std::string& sequence, int i, const LocatorResult& r,
                const Joints2& joints, bool inRegion) {
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  for (const Vec2f& j : joints) {
    x0 = std::min(x0, j.x());
    y0 = std::min(y0, j.y());
    x1 = std::max(x1, j.x());
    y1 = std::max(y1, j.y());
  }
  std::printf("%s %s %d: centre (%.0f, %.0f) side %.0f u_max %.3f share %.2f; joints x %.0f..%.0f y %.0f..%.0f%s\n",
              label, sequence.c_str(), i, r.centreX, r.centreY, r.side, r.uMax, r.modeShare, x0, x1, y0, y1,
              inRegion ? "" : "  MISSED");
}

Rates runScene(const sim::SimulationConfig& config, const char* label) {
  sim::FrameSimulator simulator(model(), defaultGlove(), config);
  const int width = config.camera.width, height = config.camera.height;
  auto locator = HistogramLocator::create(HistogramLocatorConfig{}, width, height);
  EXPECT_TRUE(locator) << locator.message();
  Rates rates;
  if (!locator) return rates;
  const bool verbose = std::getenv("CHROMOCAP_LOCATE_VERBOSE") != nullptr;
  const int frames = framesPerSequence();
  for (const std::string& name : poses::Sequence::names()) {
    auto seq = poses::Sequence::make(name, frames, 11);
    EXPECT_TRUE(seq) << seq.message();
    if (!seq) continue;
    ImageRegion previous;  // the last frame's classification region (tracking mode)
    for (int i = 0; i < frames; ++i) {
      const sim::SimulatedFrame frame = simulator.render(seq.value(), i);
      {
        const ImageRegion search = previous.empty() ? ImageRegion::whole(width, height)
                                                    : searchRegionAround(previous, kSearchFactor, width, height);
        LocatorResult tracked;
        const auto start = std::chrono::steady_clock::now();
        EXPECT_EQ(locator->locate(frame.image.view(), search, tracked), 0);
        rates.trackSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        previous = classificationRegion(tracked, kDefaultRegionMargin, width, height);
        rates.trackedInRegion += holdsJoints(previous, frame.truth.joints2);
      }
      LocatorResult result;
      const auto start = std::chrono::steady_clock::now();
      EXPECT_EQ(locator->locate(frame.image.view(), ImageRegion::whole(width, height), result), 0);
      rates.locateSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const bool inRegion =
          holdsJoints(classificationRegion(result, kDefaultRegionMargin, width, height), frame.truth.joints2);
      ++rates.frames;
      rates.found += result.found;
      rates.minUniformity = std::min(rates.minUniformity, result.uMax);
      rates.inWindow += holdsJoints(classificationRegion(result, 1.0f, width, height), frame.truth.joints2);
      rates.inRegion += inRegion;
      if (verbose || !inRegion) printFrame(label, name, i, result, frame.truth.joints2, inRegion);
    }
  }
  std::printf("%s: lowest u_max %.3f; searching %.1fx around the last region: all joints inside the region %d "
              "(%.1f%%), locate %.2f ms a frame\n",
              label, rates.minUniformity, kSearchFactor, rates.trackedInRegion,
              100.0 * rates.trackedInRegion / rates.frames, 1e3 * rates.trackSeconds / rates.frames);
  std::printf("%s: %d frames, found %d; all joints inside the window %d (%.1f%%), inside the %.1fx region %d "
              "(%.1f%%); locate %.2f ms a frame (wall clock, debug-info build, shared machine)\n",
              label, rates.frames, rates.found, rates.inWindow, 100.0 * rates.inWindow / rates.frames,
              kDefaultRegionMargin, rates.inRegion, 100.0 * rates.inRegion / rates.frames,
              1e3 * rates.locateSeconds / rates.frames);
  return rates;
}

void expectRates(const Rates& r) {
  ASSERT_GT(r.frames, 0);
  EXPECT_EQ(r.found, r.frames);
  EXPECT_GE(r.inRegion, 0.99 * r.frames);
  EXPECT_GE(r.trackedInRegion, 0.99 * r.frames);
}

TEST(LocateSimulated, FindsTheHandOnADesk) {
  sim::SimulationConfig config;
  config.background = sim::BackgroundKind::Desk;
  expectRates(runScene(config, "desk"));
}

TEST(LocateSimulated, FindsTheHandAmongColourfulClutterAndDistractors) {
  sim::SimulationConfig config;
  config.background = sim::BackgroundKind::Colourful;
  config.distractors = true;
  config.occluders = 1;
  expectRates(runScene(config, "colourful+distractors"));
}

// Without the hand in view the best window is much less uniform than the glove's (0.7..0.86 on
// the sequences above): no glove on a desk or plain clutter. The colourful scene's cube of
// glove-coloured stickers is a real colourful object; its uniformity is reported.
TEST(LocateSimulated, ReportsNoGloveWhenTheHandIsAbsent) {
  HandPose behind = HandModel::neutralPose();
  behind[dof::kTz] = -500.0f;  // behind the camera: nothing of the glove is rendered
  for (const auto kind : {sim::BackgroundKind::Plain, sim::BackgroundKind::Desk, sim::BackgroundKind::Clutter,
                          sim::BackgroundKind::Colourful}) {
    for (const bool distractors : {false, true}) {
      sim::SimulationConfig config;
      config.background = kind;
      config.distractors = distractors;
      sim::FrameSimulator simulator(model(), defaultGlove(), config);
      auto locator = HistogramLocator::create(HistogramLocatorConfig{}, config.camera.width, config.camera.height);
      ASSERT_TRUE(locator);
      for (int f = 0; f < 3; ++f) {
        const sim::SimulatedFrame frame = simulator.renderPose(behind, f);
        LocatorResult r;
        ASSERT_EQ(locator->locate(frame.image.view(), ImageRegion::whole(frame.image.width(), frame.image.height()), r), 0);
        std::printf("no hand, background %d, distractors %d, frame %d: u_max %.3f, found %d\n", static_cast<int>(kind),
                    distractors, f, r.uMax, r.found);
        if (!distractors) {
          EXPECT_FALSE(r.found);
        }
      }
    }
  }
}

// §5.1 with background subtraction (static camera): once the empty colourful scene is learnt,
// the cube and the mousepad are background, so the masked search no longer mistakes them for
// a glove, and the glove is still found as the sequence plays (model frozen under it).
TEST(LocateSimulated, BackgroundSubtractionRemovesTheStaticDistractors) {
  sim::SimulationConfig config;
  config.background = sim::BackgroundKind::Colourful;
  config.distractors = true;
  sim::FrameSimulator simulator(model(), defaultGlove(), config);
  const int width = config.camera.width, height = config.camera.height;
  const ImageRegion whole = ImageRegion::whole(width, height);
  auto locator = HistogramLocator::create(HistogramLocatorConfig{}, width, height);
  auto background = BackgroundModel::create(BackgroundModelConfig{}, width, height);
  ASSERT_TRUE(locator && background);
  Image<std::uint8_t> mask(width, height, 1);
  HandPose behind = HandModel::neutralPose();
  behind[dof::kTz] = -500.0f;
  for (int f = 0; f < 40; ++f) ASSERT_EQ(background->update(simulator.renderPose(behind, f).image.view()), 0);
  const sim::SimulatedFrame empty = simulator.renderPose(behind, 40);
  LocatorResult plain, masked;
  ASSERT_EQ(locator->locate(empty.image.view(), whole, plain), 0);
  ASSERT_EQ(background->foreground(empty.image.view(), whole, mask.view()), 0);
  ASSERT_EQ(locator->locate(empty.image.view(), whole, masked, std::as_const(mask).view()), 0);
  std::printf("empty colourful scene: u_max %.3f unmasked, %.3f masked\n", plain.uMax, masked.uMax);
  EXPECT_TRUE(plain.found);  // the cube
  EXPECT_FALSE(masked.found);

  auto seq = poses::Sequence::make("medley", 60, 11);
  ASSERT_TRUE(seq) << seq.message();
  int inRegion = 0;
  for (int i = 0; i < 60; ++i) {
    const sim::SimulatedFrame frame = simulator.render(seq.value(), i);
    LocatorResult r;
    ASSERT_EQ(background->foreground(frame.image.view(), whole, mask.view()), 0);
    ASSERT_EQ(locator->locate(frame.image.view(), whole, r, std::as_const(mask).view()), 0);
    const ImageRegion region = classificationRegion(r, kDefaultRegionMargin, width, height);
    ASSERT_EQ(background->update(frame.image.view(), region), 0);
    inRegion += r.found && holdsJoints(region, frame.truth.joints2);
  }
  std::printf("medley with background subtraction: all joints inside the region in %d of 60 frames\n", inRegion);
  EXPECT_GE(inRegion, 59);
}

}  // namespace
}  // namespace chromocap
