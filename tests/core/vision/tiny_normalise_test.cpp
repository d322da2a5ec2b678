#include "chromocap/tiny_normalise.h"

#include "vision_test_util.h"

#include <gtest/gtest.h>

#include <limits>

namespace chromocap {
namespace {

using testing::fillRect;

TEST(NormaliseToTiny, AKnownRectangleMapsToTheExpectedTinyRectangle) {
  Image<std::uint8_t> img(320, 240);
  fillRect(img, 100, 200, 180, 220, 3);  // 80 x 20 pixels
  // An 80-pixel crop whose left edge is pixel 100's left edge: 2x2 source pixels per cell.
  const Crop crop{139.5f, 209.5f, 40.0f};
  TinyImage tiny;
  normaliseToTiny(std::as_const(img).view(), crop, tiny);
  for (int y = 0; y < kTinySize; ++y) {
    for (int x = 0; x < kTinySize; ++x) {
      // Source rows 170..249 -> rectangle rows 200..219 are tiny rows 15..24.
      const std::uint8_t expected = (y >= 15 && y < 25) ? 3 : kBackground;
      ASSERT_EQ(tiny.at(x, y), expected) << x << "," << y;
    }
  }
}

TEST(NormaliseToTiny, OutsideTheImageIsBackground) {
  Image<std::uint8_t> img(100, 100, 6);  // all glove
  TinyImage tiny;
  normaliseToTiny(std::as_const(img).view(), Crop{9.5f, 49.5f, 40.0f}, tiny);  // x from -30.5 to 49.5
  for (int y = 0; y < kTinySize; ++y) {
    for (int x = 0; x < kTinySize; ++x) {
      // Cells of 2 px: cells 0..14 lie left of pixel 0, cell 15 starts at pixel 0.
      ASSERT_EQ(tiny.at(x, y), x < 15 ? kBackground : 6) << x << "," << y;
    }
  }
}

TEST(NormaliseToTiny, ThinTwoPixelBarsSurviveFourTimesDownsamplingAtEveryOffset) {
  for (int offset = 0; offset < 4; ++offset) {
    for (const bool vertical : {true, false}) {
      Image<std::uint8_t> img(200, 200);
      const int at = 80 + offset;
      if (vertical) {
        fillRect(img, at, 30, at + 2, 170, 7);
      } else {
        fillRect(img, 30, at, 170, at + 2, 7);
      }
      TinyImage tiny;
      normaliseToTiny(std::as_const(img).view(), Crop{99.5f, 99.5f, 80.0f}, tiny);  // 160 px -> 40: 4x
      // Cell j holds pixels 20 + 4j .. 23 + 4j: the bar (30..169) fills cells 3..36 along.
      for (int along = 3; along <= 36; ++along) {
        int found = 0;
        for (int across = 0; across < kTinySize; ++across) {
          found += (vertical ? tiny.at(across, along) : tiny.at(along, across)) == 7;
        }
        EXPECT_GE(found, 1) << "offset " << offset << (vertical ? " vertical" : " horizontal") << " at " << along;
        EXPECT_LE(found, 2);
      }
    }
  }
}

TEST(NormaliseToTiny, ACellNeedsAQuarterGlovePixelsAndTiesTakeTheLowestId) {
  Image<std::uint8_t> img(160, 160);
  // 4x4 cells (crop of 160 px). Cell (0,0): 4 glove pixels of 16 -> glove (exactly 1/4).
  fillRect(img, 0, 0, 2, 2, 5);
  // Cell (1,0): 3 of 16 -> background.
  fillRect(img, 4, 0, 7, 1, 5);
  // Cell (2,0): 2 pixels of id 9 and 2 of id 4: a tie, the lowest id wins.
  fillRect(img, 8, 0, 10, 1, 9);
  fillRect(img, 8, 1, 10, 2, 4);
  // Cell (3,0): 3 of id 2, 5 of id 8 -> the most frequent glove colour.
  fillRect(img, 12, 0, 15, 1, 2);
  fillRect(img, 12, 1, 16, 2, 8);
  img.at(12, 2) = 8;
  TinyImage tiny;
  normaliseToTiny(std::as_const(img).view(), Crop{79.5f, 79.5f, 80.0f}, tiny);
  EXPECT_EQ(tiny.at(0, 0), 5);
  EXPECT_EQ(tiny.at(1, 0), kBackground);
  EXPECT_EQ(tiny.at(2, 0), 4);
  EXPECT_EQ(tiny.at(3, 0), 8);
}

TEST(NormaliseToTiny, UpsamplesACropSmallerThanTheTinyImage) {
  Image<std::uint8_t> img(20, 20);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) img.at(5 + x, 5 + y) = static_cast<std::uint8_t>(1 + (x + y) % kColourCount);
  }
  TinyImage tiny;
  normaliseToTiny(std::as_const(img).view(), Crop{9.5f, 9.5f, 5.0f}, tiny);  // 10 px -> 40: each pixel 4x4
  for (int y = 0; y < kTinySize; ++y) {
    for (int x = 0; x < kTinySize; ++x) {
      ASSERT_EQ(tiny.at(x, y), img.at(5 + x / 4, 5 + y / 4)) << x << "," << y;
    }
  }
}

TEST(NormaliseToTiny, AnInvalidCropGivesAnEmptyTinyImage) {
  Image<std::uint8_t> img(50, 50, 3);
  TinyImage tiny;
  for (const Crop& crop : {Crop{25.0f, 25.0f, 0.0f}, Crop{25.0f, 25.0f, -4.0f},
                           Crop{25.0f, 25.0f, std::numeric_limits<float>::quiet_NaN()},
                           Crop{std::numeric_limits<float>::infinity(), 25.0f, 10.0f},
                           Crop{25.0f, 25.0f, 1e30f}}) {
    tiny.ids.fill(7);
    normaliseToTiny(std::as_const(img).view(), crop, tiny);
    EXPECT_EQ(tiny, TinyImage{}) << crop.centreX << "," << crop.centreY << "," << crop.halfSize;
  }
  normaliseToTiny(std::as_const(img).view(), Crop{25.0f, 25.0f, 10.0f}, tiny);
  EXPECT_EQ(tiny.at(20, 20), 3);
}

TEST(TinyCoordinates, MapCropCornersAndInvertEachOther) {
  const Crop crop{300.25f, 180.5f, 62.0f};
  const Vec2f corner = imageToTiny(crop, Vec2f(crop.centreX - crop.halfSize, crop.centreY - crop.halfSize));
  EXPECT_NEAR(corner.x(), -0.5f, 1e-4f);
  EXPECT_NEAR(corner.y(), -0.5f, 1e-4f);
  const Vec2f centre = imageToTiny(crop, Vec2f(crop.centreX, crop.centreY));
  EXPECT_NEAR(centre.x(), 19.5f, 1e-4f);
  EXPECT_NEAR(centre.y(), 19.5f, 1e-4f);
  const Vec2f p(271.0f, 201.3f);
  EXPECT_NEAR((tinyToImage(crop, imageToTiny(crop, p)) - p).norm(), 0.0f, 1e-3f);
}

}  // namespace
}  // namespace chromocap
