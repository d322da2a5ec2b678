// §5.3.1 on a region in one pass: the fused classify + denoise + count equals classify on the
// region followed by denoiseIds, bit for bit, with and without the foreground mask.
#include "chromocap/colour_classifier.h"

#include "colour_test_util.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace chromocap {
namespace {

using testing::SplitMix;

// A frame of glove-coloured blobs with noise and salt-and-pepper pixels of random colours, so
// the denoise has speckle, holes, edges and corners to decide everywhere.
RgbImage randomFrame(SplitMix& rng, int width, int height) {
  Image<std::uint8_t> ids(width, height);
  for (int s = 0; s < 60; ++s) {
    const int x0 = rng.below(width), y0 = rng.below(height);
    testing::fillRect(ids, x0, y0, x0 + 1 + rng.below(40), y0 + 1 + rng.below(40),
                      static_cast<std::uint8_t>(rng.below(kColourCount + 1)));
  }
  RgbImage rgb(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = rgb.pixel(x, y);
      const int id = rng.below(100) < 8 ? rng.below(kColourCount + 1) : ids.at(x, y);
      for (int ch = 0; ch < 3; ++ch) {
        const int base = id == 0 ? 128 : testing::kTestPalette[static_cast<std::size_t>(id - 1)][static_cast<std::size_t>(ch)];
        p[ch] = static_cast<std::uint8_t>(std::clamp(base + rng.below(21) - 10, 0, 255));
      }
    }
  }
  return rgb;
}

ImageRegion randomRegion(SplitMix& rng, int width, int height) {
  const int x0 = rng.below(width), y0 = rng.below(height);
  // Some regions reach the frame's border, some are one or two pixels thin.
  const int w = rng.below(4) == 0 ? width - x0 : 1 + rng.below(width - x0);
  const int h = rng.below(4) == 0 ? height - y0 : 1 + rng.below(std::min(height - y0, rng.below(3) == 0 ? 3 : height));
  return {x0, y0, x0 + w, y0 + h};
}

TEST(ClassifyRegion, EqualsClassifyThenDenoiseIdsBitForBit) {
  ColourClassifier classifier(testing::paletteModel(6.0f), 160);
  SplitMix rng(41);
  Mat3f w;
  w << 1.05f, 0.02f, -0.01f, 0.0f, 0.97f, 0.03f, -0.02f, 0.01f, 1.1f;
  classifier.setWhiteBalance(w);
  int gloveSeen = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const RgbImage frame = randomFrame(rng, 160, 120);
    const ImageRegion region = randomRegion(rng, 160, 120);
    // The reference: classify the region's pixels, then the stand-alone filter.
    Image<std::uint8_t> raw(region.width(), region.height()), expected(region.width(), region.height());
    classifier.classify(subView(frame.view(), region), raw.view());
    denoiseIds(std::as_const(raw).view(), expected.view());
    int expectedRaw = 0, expectedGlove = 0;
    for (int y = 0; y < region.height(); ++y) {
      for (int x = 0; x < region.width(); ++x) {
        expectedRaw += raw.at(x, y) != kBackground;
        expectedGlove += expected.at(x, y) != kBackground;
      }
    }
    // The output lives inside a larger buffer with a stride: nothing outside may change.
    Image<std::uint8_t> big(region.width() + 4, region.height() + 2, 0xEE);
    const IdImageView out{big.data() + big.width() + 2, region.width(), region.height(), big.width()};
    const RegionClassification got =
        classifier.classifyRegion(frame.view(), region, classifier.whiteBalanceQ12(), {}, out);
    for (int y = 0; y < region.height(); ++y) {
      for (int x = 0; x < region.width(); ++x) ASSERT_EQ(out.at(x, y), expected.at(x, y)) << trial << " " << x << "," << y;
    }
    int untouched = 0;
    for (int y = 0; y < big.height(); ++y) {
      for (int x = 0; x < big.width(); ++x) untouched += big.at(x, y) == 0xEE;
    }
    EXPECT_GE(untouched, big.width() * big.height() - region.width() * region.height());
    EXPECT_EQ(got.classified, expectedRaw);
    EXPECT_EQ(got.glovePixels, expectedGlove);
    // Count-only and without the denoise.
    EXPECT_EQ(classifier.classifyRegion(frame.view(), region, classifier.whiteBalanceQ12(), {}, {}).glovePixels,
              expectedGlove);
    RegionClassifyOptions plain;
    plain.denoise = false;
    Image<std::uint8_t> rawOut(region.width(), region.height());
    const RegionClassification r2 =
        classifier.classifyRegion(frame.view(), region, classifier.whiteBalanceQ12(), plain, rawOut.view());
    EXPECT_EQ(r2.glovePixels, expectedRaw);
    for (int y = 0; y < region.height(); ++y) {
      for (int x = 0; x < region.width(); ++x) ASSERT_EQ(rawOut.at(x, y), raw.at(x, y));
    }
    gloveSeen += expectedGlove;
  }
  EXPECT_GT(gloveSeen, 10000);  // the regions held glove colours, not only background
}

TEST(ClassifyRegion, WholeFrameEqualsTheFormerThreePasses) {
  ColourClassifier classifier(testing::paletteModel(6.0f), 640);
  SplitMix rng(5);
  const RgbImage frame = randomFrame(rng, 640, 480);
  Image<std::uint8_t> raw(640, 480), expected(640, 480), got(640, 480);
  classifier.classify(frame.view(), raw.view());
  denoiseIds(std::as_const(raw).view(), expected.view());
  int glove = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) glove += expected.at(x, y) != kBackground;
  const RegionClassification r = classifier.classifyRegion(
      frame.view(), ImageRegion::whole(640, 480), classifier.whiteBalanceQ12(), {}, got.view());
  EXPECT_EQ(r.glovePixels, glove);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) ASSERT_EQ(got.at(x, y), expected.at(x, y));
}

// §5.3.1 (end): a pixel the background mask calls background is never glove, and the mask acts
// before the denoise (as classifying a frame whose masked pixels are background would).
TEST(ClassifyRegion, ForegroundMaskSuppressesBackgroundPixelsBeforeTheDenoise) {
  ColourClassifier classifier(testing::paletteModel(6.0f), 200);
  SplitMix rng(17);
  const RgbImage frame = randomFrame(rng, 200, 150);
  Image<std::uint8_t> mask(200, 150, 1);
  testing::fillRect(mask, 0, 0, 90, 150, 0);
  for (int i = 0; i < 500; ++i) mask.at(rng.below(200), rng.below(150)) = 0;  // speckled mask
  const ImageRegion region{30, 20, 180, 140};
  RgbImage masked(200, 150);
  for (int y = 0; y < 150; ++y) {
    for (int x = 0; x < 200; ++x) {
      for (int ch = 0; ch < 3; ++ch) masked.pixel(x, y)[ch] = mask.at(x, y) ? frame.view().pixel(x, y)[ch] : 128;
    }
  }
  Image<std::uint8_t> raw(region.width(), region.height()), expected(region.width(), region.height()),
      got(region.width(), region.height());
  classifier.classify(subView(masked.view(), region), raw.view());
  denoiseIds(std::as_const(raw).view(), expected.view());
  RegionClassifyOptions options;
  options.foreground = std::as_const(mask).view();
  const RegionClassification r = classifier.classifyRegion(frame.view(), region, classifier.whiteBalanceQ12(), options, got.view());
  int glove = 0, inMaskedHalf = 0;
  for (int y = 0; y < region.height(); ++y) {
    for (int x = 0; x < region.width(); ++x) {
      ASSERT_EQ(got.at(x, y), expected.at(x, y));
      glove += got.at(x, y) != kBackground;
      inMaskedHalf += x + region.x0 < 90 && got.at(x, y) != kBackground;
    }
  }
  EXPECT_EQ(r.glovePixels, glove);
  EXPECT_GT(glove, 1000);
  EXPECT_EQ(inMaskedHalf, 0);
}

// W is an argument: the same classifier classifies one region under two illuminants without
// any rebuild, and a per-call W equals setWhiteBalance of the same matrix.
TEST(ClassifyRegion, WhiteBalanceIsPerCall) {
  ColourClassifier classifier(testing::paletteModel(5.0f), 128);
  const Garment& glove = defaultGlove();
  Image<std::uint8_t> patches(128, 128);
  testing::drawPatchHand(patches, 70, 80, 40);
  const Vec3f gain(1.0f, 0.8f, 0.6f);
  RgbImage frame(128, 128);
  testing::renderFrame(patches, glove, testing::paletteModel(5.0f), Mat3f(gain.asDiagonal()), 3.0f, {128, 128, 128}, 3, frame);
  const ImageRegion region = ImageRegion::whole(128, 128);
  const WhiteBalanceQ12 correct = WhiteBalanceQ12::fromMatrix(Mat3f(gain.cwiseInverse().asDiagonal()));
  const int uncorrected = classifier.classifyRegion(frame.view(), region, WhiteBalanceQ12{}, {}, {}).glovePixels;
  const int corrected = classifier.classifyRegion(frame.view(), region, correct, {}, {}).glovePixels;
  int hand = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) hand += patches.at(x, y) != 0;
  EXPECT_LT(uncorrected, hand / 2);
  EXPECT_GT(corrected, hand * 95 / 100);
  classifier.setWhiteBalance(gain.cwiseInverse().asDiagonal());
  EXPECT_EQ(classifier.whiteBalanceQ12(), correct);
}

}  // namespace
}  // namespace chromocap
