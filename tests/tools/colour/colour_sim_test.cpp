// The colour stages on the photometric simulator's frames (shading, coloured lights, noise,
// colourful backgrounds and glove-coloured distractors) rather than flat synthetic patches:
// §5.3.5's W* under a coloured light, and §5.3.3's refinement against the plain classifier.
#include "sim/frame_simulator.h"

#include "chromocap/colour_classifier.h"
#include "chromocap/pose_assisted_classifier.h"
#include "chromocap/white_balance_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace chromocap {
namespace {

const HandModel& handModel() {
  static const HandModel m = HandModel::create();
  return m;
}

HandPose pose(float dxMm, float dyMm) {
  HandPose q = HandModel::neutralPose();
  q[dof::kTx] += dxMm;
  q[dof::kTy] += dyMm;
  return q;
}

// §5.2 with the simulator's truth as the scribbles: patch interiors (3x3 of one colour) of
// frames under the default white light.
ColourModel fitModel() {
  std::vector<std::vector<RgbSample>> samples(kColourCount);
  for (int i = 0; i < 4; ++i) {
    sim::SimulationConfig c;
    c.seed = 100 + static_cast<std::uint64_t>(i);
    sim::FrameSimulator simulator(handModel(), defaultGlove(), c);
    HandPose q = pose(-30.0f + 20.0f * static_cast<float>(i), 0.0f);
    q[dof::kRy] += 0.4f * static_cast<float>(i - 1);
    const sim::SimulatedFrame f = simulator.renderPose(q, i);
    const Image<std::uint8_t>& ids = f.truth.colourIds;
    for (int y = 1; y + 1 < ids.height(); ++y) {
      for (int x = 1; x + 1 < ids.width(); ++x) {
        const std::uint8_t id = ids.at(x, y);
        bool interior = id != kBackground;
        for (int v = -1; v <= 1 && interior; ++v)
          for (int u = -1; u <= 1; ++u) interior = interior && ids.at(x + u, y + v) == id;
        if (!interior) continue;
        const std::uint8_t* p = f.image.view().pixel(x, y);
        samples[id - 1u].push_back({p[0], p[1], p[2]});
      }
    }
  }
  Result<ColourModel> m = fitColourModel(samples);
  EXPECT_TRUE(m.isOk()) << m.message();
  return m.isOk() ? *m : ColourModel{};
}

const ColourModel& colourModel() {
  static const ColourModel m = fitModel();
  return m;
}

// The glove's bounding box with a margin, clipped to the frame.
ImageRegion gloveRegion(const Image<std::uint8_t>& ids, int margin) {
  ImageRegion r{ids.width(), ids.height(), 0, 0};
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      if (ids.at(x, y) == kBackground) continue;
      r = {std::min(r.x0, x), std::min(r.y0, y), std::max(r.x1, x + 1), std::max(r.y1, y + 1)};
    }
  }
  return ImageRegion{r.x0 - margin, r.y0 - margin, r.x1 + margin, r.y1 + margin}.clippedTo(ids.width(), ids.height());
}

struct Rates {
  double correct = 0, incorrect = 0;  // shares of the glove pixels in the region
};

Rates rates(const sim::GroundTruth& truth, const ImageRegion& region, ConstIdImageView ids) {
  Rates r;
  int glove = 0;
  for (int y = 0; y < region.height(); ++y) {
    for (int x = 0; x < region.width(); ++x) {
      const std::uint8_t t = truth.colourIds.at(x + region.x0, y + region.y0);
      const std::uint8_t got = ids.at(x, y);
      glove += t != kBackground;
      if (got != kBackground) (got == t ? r.correct : r.incorrect) += 1.0;
    }
  }
  r.correct /= glove;
  r.incorrect /= glove;
  return r;
}

TEST(ColourOnSimulatedFrames, OneWhiteBalanceUpdateUndoesAColouredLight) {
  const ColourModel& model = colourModel();
  ColourClassifier classifier(model, 640);
  const auto share = [&](const sim::SimulatedFrame& f, const ImageRegion& region, const WhiteBalanceQ12& w) {
    Image<std::uint8_t> ids(region.width(), region.height());
    classifier.classifyRegion(f.image.view(), region, w, {}, ids.view());
    return rates(f.truth, region, std::as_const(ids).view()).correct;
  };
  sim::SimulationConfig white;
  white.seed = 11;
  const sim::SimulatedFrame reference = sim::FrameSimulator(handModel(), defaultGlove(), white).renderPose(pose(10, 5), 3);
  sim::SimulationConfig warm = white;
  warm.lights = {sim::Light{sim::defaultKeyLight().direction, Vec3f(1.0f, 0.75f, 0.45f), 0.75f}};
  warm.ambient = Vec3f(0.25f, 0.19f, 0.11f);
  const sim::SimulatedFrame frame = sim::FrameSimulator(handModel(), defaultGlove(), warm).renderPose(pose(10, 5), 3);
  const ImageRegion region = gloveRegion(frame.truth.patchIds, 20);
  const double whiteShare = share(reference, region, WhiteBalanceQ12{});
  const double before = share(frame, region, WhiteBalanceQ12{});
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), Mat3f::Identity());
  ASSERT_TRUE(tracker.isOk());
  const WhiteBalanceUpdate u = tracker->update(frame.image.view(), region, frame.truth.patchIds.view(), {});
  ASSERT_TRUE(u.updated);
  const double after = share(frame, region, tracker->whiteBalanceQ12());
  std::printf("simulated warm light: %.1f%% of the glove correct under W = I, %.1f%% after one update "
              "(white light, W = I: %.1f%%; %d colours)\n", 100 * before, 100 * after, 100 * whiteShare, u.colours);
  EXPECT_LT(before, whiteShare - 0.2);
  EXPECT_GT(after, whiteShare - 0.03);
}

TEST(ColourOnSimulatedFrames, PoseAssistedClassificationBeatsThePlainOneInClutter) {
  const ColourModel& model = colourModel();
  sim::SimulationConfig c;
  c.background = sim::SimulationConfig::Background::Colourful;
  c.distractors = true;
  c.seed = 21;
  sim::FrameSimulator simulator(handModel(), defaultGlove(), c);
  const sim::SimulatedFrame frame = simulator.renderPose(pose(0, 0), 5);
  // The blended pose: a little off the truth (4 mm right, 3 mm down, a slight turn).
  HandPose off = pose(4, 3);
  off[dof::kRz] += 0.05f;
  const sim::SimulatedFrame predicted = simulator.renderPose(off, 5);
  const ImageRegion region = gloveRegion(frame.truth.patchIds, 40);
  const float scale = static_cast<float>(std::max(region.width(), region.height()) - 80);

  ColourClassifier plain(model, 640);
  RegionClassifyOptions options;
  Image<std::uint8_t> ids(region.width(), region.height()), colours(region.width(), region.height()),
      patches(region.width(), region.height());
  plain.classifyRegion(frame.image.view(), region, WhiteBalanceQ12{}, options, ids.view());
  const Rates p = rates(frame.truth, region, std::as_const(ids).view());
  Result<PoseAssistedClassifier> pac = PoseAssistedClassifier::create(model, defaultGlove());
  ASSERT_TRUE(pac.isOk());
  pac->classify({frame.image.view(), region, WhiteBalanceQ12{}, predicted.truth.patchIds.view(), scale, {}},
                {colours.view(), patches.view()});
  const Rates r = rates(frame.truth, region, std::as_const(colours).view());
  int labelled = 0, rightPatch = 0;
  for (int y = 0; y < region.height(); ++y) {
    for (int x = 0; x < region.width(); ++x) {
      const std::uint8_t t = frame.truth.patchIds.at(x + region.x0, y + region.y0);
      if (t == 0 || colours.at(x, y) != frame.truth.colourIds.at(x + region.x0, y + region.y0)) continue;
      ++labelled;
      rightPatch += patches.at(x, y) == t;
    }
  }
  std::printf("simulated clutter, region %dx%d: plain (T = 3, denoised) %.1f%% correct / %.1f%% incorrect; "
              "pose-assisted (T = 5) %.1f%% / %.1f%%; right patch on %.1f%% of the correct pixels\n",
              region.width(), region.height(), 100 * p.correct, 100 * p.incorrect, 100 * r.correct,
              100 * r.incorrect, 100.0 * rightPatch / std::max(labelled, 1));
  EXPECT_GT(r.correct, p.correct);
  EXPECT_LE(r.incorrect, p.incorrect);
  EXPECT_GT(static_cast<double>(rightPatch), 0.97 * labelled);
}

}  // namespace
}  // namespace chromocap
