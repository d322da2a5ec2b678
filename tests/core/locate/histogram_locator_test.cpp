// §5.1 histogram locator on synthetic frames: the glove-like blob is found (position and
// scale), beats peaky distractors, and a frame without one reports low confidence; the
// integral histogram equals a brute-force count; region and mask restrict the search.
#include "chromocap/histogram_locator.h"

#include "chromocap/io.h"
#include "locate_test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <utility>
#include <cmath>

namespace chromocap {
namespace {

using testing::SplitMix;

constexpr int kW = 640, kH = 480;

HistogramLocator makeLocator(const HistogramLocatorConfig& config = {}) {
  auto l = HistogramLocator::create(config, kW, kH);
  EXPECT_TRUE(l) << l.message();
  return std::move(l.value());
}

LocatorResult locateIn(HistogramLocator& l, const RgbImage& img, const ImageRegion& region) {
  LocatorResult r;
  EXPECT_EQ(l.locate(img.view(), region, r), 0);
  return r;
}

LocatorResult locateWhole(HistogramLocator& l, const RgbImage& img) {
  return locateIn(l, img, ImageRegion::whole(kW, kH));
}

void expectOnGlove(const LocatorResult& r, int cx, int cy, int size) {
  EXPECT_TRUE(r.found);
  EXPECT_GT(r.confidence, 0.5f);
  EXPECT_LT(std::hypot(r.centreX - static_cast<float>(cx), r.centreY - static_cast<float>(cy)), 0.25f * size)
      << "centre (" << r.centreX << ", " << r.centreY << ") vs (" << cx << ", " << cy << ")";
  EXPECT_GT(r.side, 0.5f * size);
  EXPECT_LT(r.side, 1.3f * size);
}

TEST(HistogramLocator, FindsAGloveOnAPlainBackground) {
  HistogramLocator l = makeLocator();
  for (const int size : {130, 200, 300}) {
    SplitMix rng(static_cast<std::uint64_t>(size));
    RgbImage img = testing::plainFrame(kW, kH);
    const ImageRegion box = testing::drawGlove(img, 400, 260, size, rng);
    testing::addNoise(img, rng, 4);
    const LocatorResult r = locateWhole(l, img);
    expectOnGlove(r, (box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2, size);
    EXPECT_GT(r.modeShare, 0.9f);
  }
}

TEST(HistogramLocator, FindsAGloveOnATexturedBackground) {
  HistogramLocator l = makeLocator();
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SplitMix rng(seed);
    RgbImage img = testing::texturedFrame(kW, kH, rng);
    const int cx = 150 + rng.below(340), cy = 130 + rng.below(220);
    const ImageRegion box = testing::drawGlove(img, cx, cy, 180, rng);
    testing::addNoise(img, rng, 4);
    expectOnGlove(locateWhole(l, img), (box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2, 180);
  }
}

// Two gloves apart: the first mode is locate()'s answer (bit for bit), the second the other
// glove, found over the windows that do not overlap the first; a third finds nothing on the
// plain background and the count says so.
TEST(HistogramLocator, LocateModesFindsTheSecondColourfulObject) {
  HistogramLocator l = makeLocator();
  SplitMix rng(11);
  RgbImage img = testing::plainFrame(kW, kH);
  const ImageRegion a = testing::drawGlove(img, 160, 200, 170, rng);
  const ImageRegion b = testing::drawGlove(img, 480, 300, 150, rng);
  testing::addNoise(img, rng, 4);
  const LocatorResult single = locateWhole(l, img);
  std::array<LocatorResult, 3> modes{};
  ASSERT_EQ(l.locateModes(img.view(), ImageRegion::whole(kW, kH), modes), 2);
  EXPECT_EQ(modes[0].centreX, single.centreX);
  EXPECT_EQ(modes[0].centreY, single.centreY);
  EXPECT_EQ(modes[0].side, single.side);
  EXPECT_EQ(modes[0].uMax, single.uMax);
  EXPECT_FALSE(modes[2].found);
  const bool firstIsA = modes[0].centreX < kW / 2;
  const ImageRegion& first = firstIsA ? a : b;
  const ImageRegion& second = firstIsA ? b : a;
  for (const auto& [mode, glove] : {std::pair{modes[0], first}, std::pair{modes[1], second}}) {
    EXPECT_TRUE(mode.found);
    EXPECT_TRUE(glove.contains(static_cast<int>(mode.centreX), static_cast<int>(mode.centreY)))
        << "centre (" << mode.centreX << ", " << mode.centreY << ")";
    EXPECT_GT(mode.side, 0.4f * static_cast<float>(glove.width()));
  }
}

// Peaky histograms: a large saturated single-colour object and a two-colour striped one, both
// in glove colours, are less uniform than the glove (Figure 5-3's mousepad).
TEST(HistogramLocator, GloveBeatsSingleColourAndStripedObjects) {
  HistogramLocator l = makeLocator();
  SplitMix rng(7);
  RgbImage img = testing::texturedFrame(kW, kH, rng);
  testing::fillRect(img, 20, 20, 260, 220, testing::kGlovePalette[0]);
  testing::drawStripes(img, 360, 20, 260, 180, 8, testing::kGlovePalette[2], testing::kGlovePalette[7]);
  const ImageRegion box = testing::drawGlove(img, 320, 360, 160, rng);
  testing::addNoise(img, rng, 4);
  expectOnGlove(locateWhole(l, img), (box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2, 160);
}

TEST(HistogramLocator, ReportsLowConfidenceWithoutAGlove) {
  HistogramLocator l = makeLocator();
  SplitMix rng(3);
  RgbImage grey = testing::plainFrame(kW, kH, {120, 120, 120});
  testing::addNoise(grey, rng, 6);
  RgbImage dark = testing::plainFrame(kW, kH, {12, 10, 14});  // chrominance is noise here
  testing::addNoise(dark, rng, 8);
  RgbImage desk = testing::texturedFrame(kW, kH, rng);
  testing::addNoise(desk, rng, 4);
  RgbImage peaky = testing::texturedFrame(kW, kH, rng);
  testing::fillRect(peaky, 100, 100, 300, 300, testing::kGlovePalette[5]);
  testing::drawStripes(peaky, 350, 150, 200, 200, 6, testing::kGlovePalette[1], testing::kGlovePalette[8]);
  for (const RgbImage* img : {&grey, &dark, &desk, &peaky}) {
    const LocatorResult r = locateWhole(l, *img);
    EXPECT_FALSE(r.found) << "u_max " << r.uMax;
    EXPECT_EQ(r.confidence, 0.0f);
    EXPECT_LT(r.uMax, 0.5f);
  }
  const LocatorResult black = locateWhole(l, testing::plainFrame(kW, kH, {0, 0, 0}));
  EXPECT_FALSE(black.found);
  EXPECT_EQ(black.uMax, 0.0f);
}

// Window counts from the integral histogram equal a brute-force count of the same sampled
// pixels, for random windows of every scale, on random images (and on a search region).
TEST(HistogramLocator, IntegralHistogramEqualsBruteForce) {
  HistogramLocator l = makeLocator();
  const int cell = l.config().cellSize, stride = l.config().sampleStride;
  SplitMix rng(11);
  for (int image = 0; image < 3; ++image) {
    RgbImage img(kW, kH);
    for (std::size_t i = 0; i < static_cast<std::size_t>(kW) * kH * 3; ++i) img.data()[i] = static_cast<std::uint8_t>(rng.below(256));
    const ImageRegion region = image == 2 ? ImageRegion{97, 55, 530, 470} : ImageRegion::whole(kW, kH);
    (void)locateIn(l, img, region);
    const int gx0 = region.x0 / cell, gy0 = region.y0 / cell;
    const int gx1 = std::min((region.x1 + cell - 1) / cell, kW / cell), gy1 = std::min((region.y1 + cell - 1) / cell, kH / cell);
    for (const int n : l.scaleCells()) {
      for (int trial = 0; trial < 6; ++trial) {
        const int cx = gx0 + rng.below(gx1 - gx0 - n + 1), cy = gy0 + rng.below(gy1 - gy0 - n + 1);
        std::array<std::uint16_t, kChromaBins> fast{};
        l.windowCounts(cx, cy, n, fast);
        std::array<int, kChromaBins + 1> brute{};
        for (int y = cy * cell; y < (cy + n) * cell; y += stride) {
          for (int x = cx * cell; x < (cx + n) * cell; x += stride) {
            const std::uint8_t* p = img.pixel(x, y);
            ++brute[static_cast<std::size_t>(l.binOf(p[0], p[1], p[2]))];
          }
        }
        for (int b = 0; b < kChromaBins; ++b) {
          ASSERT_EQ(fast[static_cast<std::size_t>(b)], brute[static_cast<std::size_t>(b)])
              << "bin " << b << " of the " << n << "-cell window at cell (" << cx << ", " << cy << ")";
        }
      }
    }
  }
}

TEST(HistogramLocator, BinsFollowTheChrominanceAndSkipDarkAndClippedPixels) {
  HistogramLocator l = makeLocator();
  // Same chrominance, different brightness: same bin (the quantised table is exact for these).
  EXPECT_EQ(l.binOf(200, 80, 40), l.binOf(100, 40, 20));
  EXPECT_NE(l.binOf(200, 80, 40), l.binOf(80, 200, 40));
  EXPECT_EQ(l.binOf(10, 20, 15), kChromaBins);      // r + g + b below minIntensitySum
  EXPECT_EQ(l.binOf(255, 255, 255), kChromaBins);   // clipped
  EXPECT_LT(l.binOf(250, 252, 200), kChromaBins);   // one channel below clipLevel: has a colour
  for (const auto& c : testing::kGlovePalette) EXPECT_LT(l.binOf(c[0], c[1], c[2]), kChromaBins);
  // The ten glove colours land in ten different bins.
  std::array<bool, kChromaBins> used{};
  for (const auto& c : testing::kGlovePalette) {
    const auto b = static_cast<std::size_t>(l.binOf(c[0], c[1], c[2]));
    EXPECT_FALSE(used[b]);
    used[b] = true;
  }
}

TEST(HistogramLocator, WholeImageRegionEqualsTheFullSearchAndARegionFindsTheGlove) {
  HistogramLocator l = makeLocator();
  SplitMix rng(5);
  RgbImage img = testing::texturedFrame(kW, kH, rng);
  const ImageRegion box = testing::drawGlove(img, 470, 300, 170, rng);
  testing::fillRect(img, 40, 40, 200, 200, testing::kGlovePalette[3]);
  testing::addNoise(img, rng, 4);
  const LocatorResult full = locateWhole(l, img);
  for (const ImageRegion& whole : {ImageRegion::whole(kW, kH), ImageRegion{-50, -20, kW + 30, kH + 99}}) {
    const LocatorResult r = locateIn(l, img, whole);
    EXPECT_EQ(r.centreX, full.centreX);
    EXPECT_EQ(r.centreY, full.centreY);
    EXPECT_EQ(r.side, full.side);
    EXPECT_EQ(r.uMax, full.uMax);
    EXPECT_EQ(r.windows, full.windows);
  }
  const ImageRegion crop{box.x0 - 20, box.y0 - 10, box.x1 + 10, box.y1 + 25};
  const LocatorResult around = locateIn(l, img, searchRegionAround(crop, 1.5f, kW, kH));
  expectOnGlove(around, (box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2, 170);
  EXPECT_LT(around.windows, full.windows / 4);
  // A region away from the glove holds only the single-colour block: nothing found.
  EXPECT_FALSE(locateIn(l, img, ImageRegion{0, 0, 260, 260}).found);
  // A region too small for any window.
  const LocatorResult tiny = locateIn(l, img, ImageRegion{300, 300, 340, 340});
  EXPECT_FALSE(tiny.found);
  EXPECT_EQ(tiny.windows, 0);
  EXPECT_FALSE(locateIn(l, img, ImageRegion{}).found);
}

TEST(HistogramLocator, ForegroundMaskHidesBackgroundCells) {
  HistogramLocator l = makeLocator();
  SplitMix rng(9);
  RgbImage img = testing::plainFrame(kW, kH);
  const ImageRegion left = testing::drawGlove(img, 160, 240, 170, rng);
  const ImageRegion right = testing::drawGlove(img, 480, 240, 170, rng);
  Image<std::uint8_t> mask(kW, kH, 1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW / 2; ++x) mask.at(x, y) = 0;  // the left glove is "background"
  }
  LocatorResult r;
  ASSERT_EQ(l.locate(img.view(), ImageRegion::whole(kW, kH), r, std::as_const(mask).view()), 0);
  expectOnGlove(r, (right.x0 + right.x1) / 2, (right.y0 + right.y1) / 2, 170);
  mask.fill(0);
  ASSERT_EQ(l.locate(img.view(), ImageRegion::whole(kW, kH), r, std::as_const(mask).view()), 0);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.uMax, 0.0f);
  (void)left;
}

TEST(HistogramLocator, RefusesFramesOfAnotherSize) {
  HistogramLocator l = makeLocator();
  const RgbImage small = testing::plainFrame(320, 240);
  LocatorResult r;
  r.centreX = 42.0f;
  EXPECT_EQ(l.locate(small.view(), ImageRegion::whole(320, 240), r), kErrInvalid);
  EXPECT_EQ(r.centreX, 42.0f);
  const RgbImage img = testing::plainFrame(kW, kH);
  Image<std::uint8_t> mask(10, 10, 1);
  EXPECT_EQ(l.locate(img.view(), ImageRegion::whole(kW, kH), r, std::as_const(mask).view()), kErrInvalid);
}

}  // namespace
}  // namespace chromocap
