// The §5.1 background model: a static scene is learnt, a moving blob is foreground, and the
// freeze rule keeps a blob that holds still from being learnt into the background.
#include "chromocap/background_model.h"

#include "chromocap/io.h"
#include "locate_test_util.h"

#include <gtest/gtest.h>

namespace chromocap {
namespace {

using testing::SplitMix;

constexpr int kW = 320, kH = 240;

struct Counts {
  int inside = 0, insideForeground = 0, outside = 0, outsideForeground = 0;
};

Counts countMask(const Image<std::uint8_t>& mask, const ImageRegion& blob) {
  Counts c;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const bool fg = mask.at(x, y) != 0;
      if (blob.contains(x, y)) {
        ++c.inside;
        c.insideForeground += fg;
      } else {
        ++c.outside;
        c.outsideForeground += fg;
      }
    }
  }
  return c;
}

RgbImage sceneWithBlob(const RgbImage& scene, const ImageRegion& blob, SplitMix& rng) {
  RgbImage img = scene;
  SplitMix patches(1);
  for (int y = blob.y0; y < blob.y1; y += 10) {
    for (int x = blob.x0; x < blob.x1; x += 10) {
      testing::fillRect(img, x, y, std::min(x + 10, blob.x1), std::min(y + 10, blob.y1),
                        testing::kGlovePalette[static_cast<std::size_t>(patches.below(10))]);
    }
  }
  testing::addNoise(img, rng, 3);
  return img;
}

TEST(BackgroundModel, MovingBlobIsForegroundAndTheSceneIsNot) {
  SplitMix rng(4);
  const RgbImage scene = testing::texturedFrame(kW, kH, rng);
  auto model = BackgroundModel::create(BackgroundModelConfig{}, kW, kH);
  ASSERT_TRUE(model) << model.message();
  Image<std::uint8_t> mask(kW, kH, 7);
  ASSERT_EQ(model->foreground(scene.view(), ImageRegion::whole(kW, kH), mask.view()), 0);
  EXPECT_EQ(countMask(mask, {}).outsideForeground, kW * kH);  // nothing learnt yet: all foreground
  for (int i = 0; i < 40; ++i) {
    RgbImage noisy = scene;
    testing::addNoise(noisy, rng, 3);
    ASSERT_EQ(model->update(noisy.view()), 0);
  }
  EXPECT_TRUE(model->initialised());
  for (int step = 0; step < 20; ++step) {
    const ImageRegion blob{20 + 10 * step, 60, 80 + 10 * step, 130};
    const RgbImage frame = sceneWithBlob(scene, blob, rng);
    ASSERT_EQ(model->foreground(frame.view(), ImageRegion::whole(kW, kH), mask.view()), 0);
    const Counts c = countMask(mask, blob);
    EXPECT_GT(c.insideForeground, 0.95 * c.inside) << "step " << step;
    EXPECT_LT(c.outsideForeground, 0.01 * c.outside) << "step " << step;
    ASSERT_EQ(model->update(frame.view(), blob), 0);  // frozen under the blob, as the tracker does
  }
}

TEST(BackgroundModel, FreezeKeepsAStillBlobOutOfTheBackground) {
  SplitMix rng(8);
  const RgbImage scene = testing::texturedFrame(kW, kH, rng);
  const ImageRegion blob{100, 80, 180, 160};
  auto frozen = BackgroundModel::create(BackgroundModelConfig{}, kW, kH);
  auto learning = BackgroundModel::create(BackgroundModelConfig{}, kW, kH);
  ASSERT_TRUE(frozen && learning);
  for (int i = 0; i < 30; ++i) {
    ASSERT_EQ(frozen->update(scene.view()), 0);
    ASSERT_EQ(learning->update(scene.view()), 0);
  }
  const RgbImage still = sceneWithBlob(scene, blob, rng);
  for (int i = 0; i < 300; ++i) {  // ten seconds at 30 fps, 2^-5 a frame
    ASSERT_EQ(frozen->update(still.view(), ImageRegion{blob.x0 - 10, blob.y0 - 10, blob.x1 + 10, blob.y1 + 10}), 0);
    ASSERT_EQ(learning->update(still.view()), 0);
  }
  Image<std::uint8_t> mask(kW, kH, 0);
  ASSERT_EQ(frozen->foreground(still.view(), ImageRegion::whole(kW, kH), mask.view()), 0);
  const Counts kept = countMask(mask, blob);
  EXPECT_GT(kept.insideForeground, 0.95 * kept.inside);
  EXPECT_LT(kept.outsideForeground, 0.01 * kept.outside);
  ASSERT_EQ(learning->foreground(still.view(), ImageRegion::whole(kW, kH), mask.view()), 0);
  EXPECT_LT(countMask(mask, blob).insideForeground, 0.05 * kept.inside);  // without the rule: absorbed
}

TEST(BackgroundModel, ForegroundWritesOnlyTheRegion) {
  const RgbImage scene = testing::plainFrame(kW, kH);
  auto model = BackgroundModel::create(BackgroundModelConfig{}, kW, kH);
  ASSERT_TRUE(model);
  ASSERT_EQ(model->update(scene.view()), 0);
  Image<std::uint8_t> mask(kW, kH, 9);
  ASSERT_EQ(model->foreground(scene.view(), ImageRegion{10, 20, 30, 40}, mask.view()), 0);
  EXPECT_EQ(mask.at(10, 20), 0);
  EXPECT_EQ(mask.at(29, 39), 0);
  EXPECT_EQ(mask.at(30, 39), 9);
  EXPECT_EQ(mask.at(9, 20), 9);
}

// learnUpdates: a pixel is background only after that many agreeing updates in a row; one that
// changes before (a blob moving through the unfrozen scene) starts again and stays foreground.
TEST(BackgroundModel, APixelIsUnknownUntilSeenAgreeingLearnUpdatesTimes) {
  BackgroundModelConfig c;
  c.learnUpdates = 4;
  auto model = BackgroundModel::create(c, kW, kH);
  ASSERT_TRUE(model);
  SplitMix rng(3);
  const RgbImage scene = testing::plainFrame(kW, kH);
  const ImageRegion whole = ImageRegion::whole(kW, kH);
  Image<std::uint8_t> mask(kW, kH);
  for (int i = 0; i < 3; ++i) {
    RgbImage noisy = scene;
    testing::addNoise(noisy, rng, 3);
    ASSERT_EQ(model->update(noisy.view()), 0);
    ASSERT_EQ(model->foreground(noisy.view(), whole, mask.view()), 0);
    EXPECT_EQ(countMask(mask, {}).outsideForeground, kW * kH) << "update " << i + 1;
    EXPECT_FALSE(model->known(5, 5));
  }
  // A blob appears on the fourth update: the scene is known, the blob's pixels start again.
  const ImageRegion blob{100, 80, 160, 140};
  const RgbImage withBlob = sceneWithBlob(scene, blob, rng);
  ASSERT_EQ(model->update(withBlob.view()), 0);
  ASSERT_EQ(model->foreground(withBlob.view(), whole, mask.view()), 0);
  const Counts c1 = countMask(mask, blob);
  EXPECT_EQ(c1.insideForeground, c1.inside);
  EXPECT_LT(c1.outsideForeground, c1.outside / 100);
  EXPECT_TRUE(model->known(5, 5));
  EXPECT_FALSE(model->known(130, 110));
  // Gone again: its pixels are unknown (foreground) although the scene is back.
  ASSERT_EQ(model->update(scene.view()), 0);
  ASSERT_EQ(model->foreground(scene.view(), whole, mask.view()), 0);
  EXPECT_EQ(countMask(mask, blob).insideForeground, blob.width() * blob.height());
  model->forget();
  EXPECT_FALSE(model->initialised());
  EXPECT_FALSE(model->known(5, 5));
}

// The subsampled update: only rows firstRow + k rowStride learn.
TEST(BackgroundModel, ARowStrideUpdatesOnlyItsRows) {
  auto model = BackgroundModel::create(BackgroundModelConfig{}, kW, kH);
  ASSERT_TRUE(model);
  const RgbImage scene = testing::plainFrame(kW, kH);
  ASSERT_EQ(model->update(scene.view(), {}, 1, 3), 0);
  for (int y = 0; y < 7; ++y) EXPECT_EQ(model->known(10, y), y % 3 == 1) << y;
  EXPECT_EQ(model->update(scene.view(), {}, 0, 0), kErrInvalid);
}

TEST(BackgroundModel, RefusesBadConfigsAndFrames) {
  BackgroundModelConfig c;
  c.learningShift = 16;
  const auto bad = BackgroundModel::create(c, kW, kH);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("BackgroundModelConfig.learningShift"), std::string::npos) << bad.message();
  c = {};
  c.threshold = 0.0f;
  EXPECT_NE(validateBackgroundModelConfig(c).message().find("threshold"), std::string::npos);
  c = {};
  c.minVariance = 0;
  EXPECT_NE(validateBackgroundModelConfig(c).message().find("minVariance"), std::string::npos);
  c = {};
  c.learnUpdates = 0;
  EXPECT_NE(validateBackgroundModelConfig(c).message().find("learnUpdates must be in 1..255"), std::string::npos);
  EXPECT_FALSE(BackgroundModel::create(BackgroundModelConfig{}, 0, 10));
  auto model = BackgroundModel::create(BackgroundModelConfig{}, kW, kH);
  ASSERT_TRUE(model);
  const RgbImage small = testing::plainFrame(10, 10);
  EXPECT_EQ(model->update(small.view()), kErrInvalid);
  Image<std::uint8_t> mask(10, 10);
  const RgbImage frame = testing::plainFrame(kW, kH);
  EXPECT_EQ(model->foreground(frame.view(), ImageRegion::whole(kW, kH), mask.view()), kErrInvalid);
}

}  // namespace
}  // namespace chromocap
