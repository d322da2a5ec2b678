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
  p.minPixels = -3;
  EXPECT_NE(validateMeanShiftParams(p).message().find("minPixels"), std::string::npos);
}

}  // namespace
}  // namespace chromocap
