// The static camera's background stage (core/src/tracker/background_stage.h) with the classify
// stage it masks: a still glove-coloured object is not glove once the model has seen it, the
// tracked hand is never learnt (however long it holds still), a lost track holds its freeze for
// a while only, and the per-frame calls allocate nothing.
#include "tracker/background_stage.h"
#include "tracker/classify_stage.h"

#include "../colour/colour_test_util.h"
#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace chromocap {
namespace {

constexpr int kW = 320, kH = 240;
constexpr int kHandSide = 60;
constexpr std::array<std::uint8_t, 3> kGrey{110, 112, 108};

struct Scene {
  Image<std::uint8_t> patches{kW, kH};
  ImageRegion hand;  // the hand's box (what the tracker would pass)
  RgbImage frame{kW, kH};
};

// The patch hand at (cx, cy) and, when discR > 0, a still disc of patch 1's colour.
void draw(Scene& s, int cx, int cy, int discX, int discY, int discR, std::uint32_t seed,
          const ColourModel& model) {
  std::fill_n(&s.patches.at(0, 0), kW * kH, std::uint8_t{0});
  testing::drawPatchHand(s.patches, cx, cy, kHandSide);
  s.hand = {kW, kH, 0, 0};
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (s.patches.at(x, y) != 0)
        s.hand = {std::min(s.hand.x0, x), std::min(s.hand.y0, y), std::max(s.hand.x1, x + 1),
                  std::max(s.hand.y1, y + 1)};
  for (int y = discY - discR; y <= discY + discR && discR > 0; ++y)
    for (int x = discX - discR; x <= discX + discR; ++x)
      if ((x - discX) * (x - discX) + (y - discY) * (y - discY) <= discR * discR) s.patches.at(x, y) = 1;
  testing::renderFrame(s.patches, defaultGlove(), model, Mat3f::Identity(), 2.0f, kGrey, seed, s.frame);
}

int gloveInside(ConstIdImageView ids, const ImageRegion& r) {
  int n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) n += ids.row(y)[x] != kBackground;
  return n;
}

struct Stages {
  tracking::BackgroundStage background;
  tracking::ClassifyStage masked;
  tracking::ClassifyStage plain;  // the same classification without the mask
};

Stages makeStages(const ColourModel& model, const StaticCameraConfig& config = {true}) {
  tracking::ClassifyStageConfig c;
  c.adaptWhiteBalance = false;
  Result<tracking::BackgroundStage> b = tracking::BackgroundStage::create(config, kW, kH);
  Result<tracking::ClassifyStage> m = tracking::ClassifyStage::create(model, defaultGlove(), kW, kH, c);
  Result<tracking::ClassifyStage> p = tracking::ClassifyStage::create(model, defaultGlove(), kW, kH, c);
  EXPECT_TRUE(b && m && p);
  return {std::move(b.value()), std::move(m.value()), std::move(p.value())};
}

int classify(tracking::ClassifyStage& stage, const RgbImage& frame) {
  bool searched = false;
  return stage.classify(frame.view(), ImageRegion::whole(kW, kH), 0, 0, searched);
}

const ImageRegion kDisc{218, 138, 243, 163};  // the disc's box (centre 230, 150, radius 12)

TEST(BackgroundStage, AStillGloveColouredDiscAgainstTheMovingHandIsNotGlove) {
  const ColourModel model = testing::paletteModel(5.0f);
  Stages s = makeStages(model);
  s.masked.useBackground(&s.background);
  Scene scene;
  // Frame 0: nothing learnt, every pixel is foreground: the disc is classified like the hand.
  draw(scene, 80, 150, 230, 150, 12, 0, model);
  classify(s.masked, scene.frame);
  EXPECT_GT(gloveInside(s.masked.ids(), kDisc), 350);
  const int handAtStart = gloveInside(s.masked.ids(), scene.hand);
  classify(s.plain, scene.frame);
  EXPECT_EQ(handAtStart, gloveInside(s.plain.ids(), scene.hand));
  // The hand waits at the left, moves to the disc and then up and down against it.
  int cx = 80, cy = 150;
  for (int t = 0; t < 70; ++t) {
    if (t >= 20 && cx < 186) cx = std::min(cx + 4, 186);
    if (cx == 186) cy = 150 + ((t / 4) % 2 == 0 ? 6 : -6);
    draw(scene, cx, cy, 230, 150, 12, static_cast<std::uint32_t>(t + 1), model);
    classify(s.masked, scene.frame);
    s.background.learn(scene.frame.view(), scene.hand);
  }
  ASSERT_LE(kDisc.x0 - scene.hand.x1, 4) << "the hand is against the disc";
  const int handMasked = gloveInside(s.masked.ids(), scene.hand);
  classify(s.plain, scene.frame);
  const int handPlain = gloveInside(s.plain.ids(), scene.hand);
  EXPECT_GT(gloveInside(s.plain.ids(), kDisc), 350) << "the disc is glove-coloured";
  EXPECT_LT(gloveInside(s.masked.ids(), kDisc), 10);
  EXPECT_GT(handMasked, handPlain * 95 / 100);
}

TEST(BackgroundStage, AHandThatHoldsStillFor60FramesIsStillGlove) {
  const ColourModel model = testing::paletteModel(5.0f);
  Stages tracked = makeStages(model);
  tracked.masked.useBackground(&tracked.background);
  StaticCameraConfig noHold{true};
  noHold.holdFrames = 0;
  Stages lost = makeStages(model, noHold);  // the same frames with no hand box: it is learnt
  lost.masked.useBackground(&lost.background);
  Scene scene;
  for (int t = 0; t < 60; ++t) {
    draw(scene, 160, 140, 0, 0, 0, static_cast<std::uint32_t>(t), model);
    classify(tracked.masked, scene.frame);
    tracked.background.learn(scene.frame.view(), scene.hand);
    classify(lost.masked, scene.frame);
    lost.background.learn(scene.frame.view(), {});
  }
  draw(scene, 160, 140, 0, 0, 0, 60, model);
  const int plain = classify(tracked.plain, scene.frame);
  EXPECT_GT(classify(tracked.masked, scene.frame), plain * 95 / 100);
  EXPECT_LT(classify(lost.masked, scene.frame), plain / 10) << "without the freeze the model learns the hand";
}

TEST(BackgroundStage, ALostTrackHoldsItsFreezeForHoldFramesThenLearns) {
  const ColourModel model = testing::paletteModel(5.0f);
  StaticCameraConfig c{true};
  c.holdFrames = 5;
  Stages s = makeStages(model, c);
  Scene scene;
  draw(scene, 160, 140, 0, 0, 0, 1, model);
  s.background.learn(scene.frame.view(), scene.hand);
  const ImageRegion held = s.background.frozen();
  const int m = static_cast<int>(
      std::ceil(c.freezeGrowth * static_cast<float>(std::max(scene.hand.width(), scene.hand.height()))));
  EXPECT_EQ(held, (ImageRegion{scene.hand.x0 - m, scene.hand.y0 - m, scene.hand.x1 + m, scene.hand.y1 + m}));
  for (int t = 0; t < c.holdFrames; ++t) {
    s.background.learn(scene.frame.view(), {});
    EXPECT_EQ(s.background.frozen(), held) << t;
  }
  s.background.learn(scene.frame.view(), {});
  EXPECT_TRUE(s.background.frozen().empty());
}

TEST(BackgroundStage, MaskLearnAndMaskedClassifyAllocateNothing) {
  const ColourModel model = testing::paletteModel(5.0f);
  Stages s = makeStages(model);
  s.masked.useBackground(&s.background);
  Scene scene;
  draw(scene, 100, 140, 230, 150, 12, 0, model);
  const long before = chromocap::testing::allocationCount();
  for (int t = 0; t < 6; ++t) {
    classify(s.masked, scene.frame);
    s.background.mask(scene.frame.view(), ImageRegion{20, 20, 300, 220});
    s.background.learn(scene.frame.view(), t < 3 ? scene.hand : ImageRegion{});
  }
  EXPECT_EQ(chromocap::testing::allocationCount() - before, 0);
}

TEST(BackgroundStage, ABadModelConfigNamesTheField) {
  StaticCameraConfig c{true};
  c.model.learnUpdates = 0;
  const Result<tracking::BackgroundStage> b = tracking::BackgroundStage::create(c, kW, kH);
  ASSERT_FALSE(b);
  EXPECT_NE(b.message().find("tracker.static_camera.model: BackgroundModelConfig.learnUpdates"), std::string::npos)
      << b.message();
}

}  // namespace
}  // namespace chromocap
