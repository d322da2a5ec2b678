#include "chromocap/mean_shift_crop.h"

#include "vision_test_util.h"

#include <gtest/gtest.h>

namespace chromocap {
namespace {

using testing::drawHand;
using testing::fillRect;

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};

Box gloveBox(const Image<std::uint8_t>& img, int xFrom = 0, int xTo = 1 << 30) {
  Box b;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = xFrom; x < std::min(xTo, img.width()); ++x) {
      if (img.at(x, y) == kBackground) continue;
      b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
    }
  }
  return b;
}

// Every pixel of the box lies inside the crop square.
void expectEncloses(const Crop& c, const Box& b) {
  EXPECT_LE(c.centreX - c.halfSize, static_cast<float>(b.x0) - 0.5f);
  EXPECT_GE(c.centreX + c.halfSize, static_cast<float>(b.x1) + 0.5f);
  EXPECT_LE(c.centreY - c.halfSize, static_cast<float>(b.y0) - 0.5f);
  EXPECT_GE(c.centreY + c.halfSize, static_cast<float>(b.y1) + 0.5f);
}

TEST(MeanShiftCrop, EnclosesAHandAnywhereAtAnySizeAndAngle) {
  int cases = 0;
  for (const float size : {24.0f, 50.0f, 90.0f}) {
    for (const float angle : {0.0f, 0.7f, 1.6f, 2.9f, 4.0f}) {
      for (const int fingers : {4, 1, 0}) {
        for (const float fx : {0.2f, 0.5f, 0.8f}) {
          for (const float fy : {0.25f, 0.5f, 0.75f}) {
            Image<std::uint8_t> img(640, 480);
            drawHand(img, fx * 640.0f, fy * 480.0f, size, angle, fingers, fingers != 1);
            Crop crop;
            ASSERT_TRUE(meanShiftCrop(std::as_const(img).view(), MeanShiftParams{}, crop));
            const Box b = gloveBox(img);
            SCOPED_TRACE(::testing::Message() << "size " << size << " angle " << angle << " fingers "
                                              << fingers << " at " << fx << "," << fy);
            expectEncloses(crop, b);
            // Tight: the square's side is the hand's longer extent.
            EXPECT_FLOAT_EQ(2.0f * crop.halfSize, static_cast<float>(std::max(b.x1 - b.x0, b.y1 - b.y0) + 1));
            ++cases;
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 3 * 5 * 3 * 9);
}

TEST(MeanShiftCrop, IgnoresASmallDistantBlob) {
  for (const bool blobLeft : {true, false}) {
    Image<std::uint8_t> img(640, 480);
    const float handX = blobLeft ? 470.0f : 170.0f;
    drawHand(img, handX, 260.0f, 60.0f, 0.3f);
    const Box hand = gloveBox(img);
    const int bx = blobLeft ? 20 : 600;
    fillRect(img, bx, 30, bx + 18, 48, 3);  // 324 pixels of a distractor
    Crop crop;
    ASSERT_TRUE(meanShiftCrop(std::as_const(img).view(), MeanShiftParams{}, crop));
    expectEncloses(crop, hand);
    const float blobCentre = static_cast<float>(bx) + 9.0f;
    EXPECT_GT(std::abs(blobCentre - crop.centreX), crop.halfSize) << "the crop includes the blob";
    EXPECT_LT(crop.halfSize, 120.0f);
  }
}

TEST(MeanShiftCrop, IgnoresSpeckleWhenSizingTheCrop) {
  Image<std::uint8_t> img(320, 240);
  drawHand(img, 160.0f, 140.0f, 40.0f, 0.0f);
  const Box hand = gloveBox(img);
  img.at(hand.x1 + 6, hand.y0 + 10) = 2;  // isolated misclassified pixels near the hand
  img.at(hand.x0 - 5, hand.y1 - 3) = 7;
  Crop crop;
  ASSERT_TRUE(meanShiftCrop(std::as_const(img).view(), MeanShiftParams{}, crop));
  EXPECT_FLOAT_EQ(2.0f * crop.halfSize, static_cast<float>(std::max(hand.x1 - hand.x0, hand.y1 - hand.y0) + 1));
}

TEST(MeanShiftCrop, FailsOnAnEmptyOrNearlyEmptyImage) {
  Image<std::uint8_t> img(640, 480);
  Crop crop{1.0f, 2.0f, 3.0f};
  EXPECT_FALSE(meanShiftCrop(std::as_const(img).view(), MeanShiftParams{}, crop));
  fillRect(img, 100, 100, 105, 105, 4);  // 25 pixels < minPixels = 30
  EXPECT_FALSE(meanShiftCrop(std::as_const(img).view(), MeanShiftParams{}, crop));
  EXPECT_EQ(crop.halfSize, 3.0f);  // untouched
  EXPECT_FALSE(meanShiftCrop(ConstIdImageView{}, MeanShiftParams{}, crop));
  fillRect(img, 100, 100, 106, 106, 4);  // 36 pixels: found
  ASSERT_TRUE(meanShiftCrop(std::as_const(img).view(), MeanShiftParams{}, crop));
  EXPECT_FLOAT_EQ(crop.centreX, 102.5f);
  EXPECT_FLOAT_EQ(crop.centreY, 102.5f);
  EXPECT_FLOAT_EQ(crop.halfSize, 3.0f);
}

TEST(MeanShiftCrop, ReadsAViewWithPaddedRows) {
  Image<std::uint8_t> wide(700, 480);
  drawHand(wide, 300.0f, 200.0f, 50.0f, 0.5f);
  fillRect(wide, 650, 0, 700, 480, 5);  // beyond the view's width: must be ignored
  const ConstIdImageView view{wide.data(), 640, 480, 700};
  Crop crop;
  ASSERT_TRUE(meanShiftCrop(view, MeanShiftParams{}, crop));
  expectEncloses(crop, gloveBox(wide, 0, 640));
  EXPECT_LT(crop.centreX + crop.halfSize, 640.0f);
}

// Figure 5-3: a glove-coloured mousepad a little beside the hand. Seeded by the located window,
// the crop holds the hand and nothing of the mousepad, however close, and the extent is the
// hand's own box; the seams between patches (gaps of a few pixels) are bridged.
TEST(SeededCrop, HoldsTheHandAndNotAnObjectBesideIt) {
  for (const int clearance : {8, 14, 30}) {
    Image<std::uint8_t> img(640, 480);
    drawHand(img, 320.0f, 240.0f, 60.0f, 0.3f);
    const Box hand = gloveBox(img);
    fillRect(img, hand.x0 - clearance - 80, hand.y0 - 10, hand.x0 - clearance, hand.y1 + 10, 4);
    // A 3-pixel seam cut across the hand: still one hand.
    for (int y = (hand.y0 + hand.y1) / 2; y < (hand.y0 + hand.y1) / 2 + 3; ++y)
      for (int x = hand.x0; x <= hand.x1; ++x) img.at(x, y) = kBackground;
    const Crop seed{static_cast<float>(hand.x0 + hand.x1) * 0.5f + 10.0f,
                    static_cast<float>(hand.y0 + hand.y1) * 0.5f - 6.0f, 55.0f};
    Crop crop;
    ImageRegion extent;
    SCOPED_TRACE(::testing::Message() << "clearance " << clearance);
    ASSERT_TRUE(seededCrop(std::as_const(img).view(), seed, MeanShiftParams{}, crop, &extent));
    EXPECT_EQ(extent, (ImageRegion{hand.x0, hand.y0, hand.x1 + 1, hand.y1 + 1}));
    expectEncloses(crop, hand);
    EXPECT_FLOAT_EQ(2.0f * crop.halfSize, static_cast<float>(std::max(hand.x1 - hand.x0, hand.y1 - hand.y0) + 1));
  }
  // Mean-shift from the whole image is pulled onto the mousepad: what the seed is for.
  Image<std::uint8_t> img(640, 480);
  drawHand(img, 320.0f, 240.0f, 60.0f, 0.3f);
  const Box hand = gloveBox(img);
  fillRect(img, hand.x0 - 30 - 80, hand.y0 - 10, hand.x0 - 30, hand.y1 + 10, 4);
  Crop pulled;
  ASSERT_TRUE(meanShiftCrop(std::as_const(img).view(), MeanShiftParams{}, pulled));
  EXPECT_LT(pulled.centreX - pulled.halfSize, static_cast<float>(hand.x0 - 30));
}

TEST(SeededCrop, RefusesAnEmptySeedOrTooFewPixels) {
  Image<std::uint8_t> img(200, 200);
  Crop crop;
  EXPECT_FALSE(seededCrop(std::as_const(img).view(), Crop{100, 100, 40}, MeanShiftParams{}, crop));
  fillRect(img, 98, 98, 102, 102, 3);  // 16 pixels < minPixels
  EXPECT_FALSE(seededCrop(std::as_const(img).view(), Crop{100, 100, 40}, MeanShiftParams{}, crop));
  EXPECT_FALSE(seededCrop(std::as_const(img).view(), Crop{100, 100, 0}, MeanShiftParams{}, crop));
  fillRect(img, 90, 90, 110, 110, 3);
  EXPECT_TRUE(seededCrop(std::as_const(img).view(), Crop{100, 100, 40}, MeanShiftParams{}, crop));
}

TEST(MeanShiftParams, ValidationNamesTheBadField) {
  EXPECT_TRUE(validateMeanShiftParams(MeanShiftParams{}).isOk());
  MeanShiftParams p;
  p.bandwidthScale = 0.0f;
  EXPECT_NE(validateMeanShiftParams(p).message().find("bandwidthScale"), std::string::npos);
  p = {};
  p.enclosureScale = 0.5f;
  EXPECT_NE(validateMeanShiftParams(p).message().find("enclosureScale"), std::string::npos);
  p = {};
  p.maxIterations = 0;
  EXPECT_NE(validateMeanShiftParams(p).message().find("maxIterations"), std::string::npos);
  p = {};
  p.gapScale = 2.0f;
  EXPECT_NE(validateMeanShiftParams(p).message().find("gapScale"), std::string::npos);
  p = {};
  p.minGapPixels = 0;
  EXPECT_NE(validateMeanShiftParams(p).message().find("minGapPixels"), std::string::npos);
  p = {};
  p.seedReach = 0.5f;
  EXPECT_NE(validateMeanShiftParams(p).message().find("seedReach"), std::string::npos);
  p = {};
  p.minPixels = -3;
  EXPECT_NE(validateMeanShiftParams(p).message().find("minPixels"), std::string::npos);
}

}  // namespace
}  // namespace chromocap
