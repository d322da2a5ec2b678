// Format conversions against values computed by hand from the BT.601 limited-range
// equations in pixel_convert.h.
#include "chromocap/platform/capture/pixel_convert.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace chromocap::platform {
namespace {

using Rgb = std::array<int, 3>;

Rgb at(const std::vector<std::uint8_t>& rgb, int width, int x, int y) {
  const std::uint8_t* p = rgb.data() + (y * width + x) * 3;
  return {p[0], p[1], p[2]};
}

TEST(YuvToRgb, HandComputedReferencePoints) {
  std::uint8_t p[3];
  yuvToRgbPixel(16, 128, 128, p);  // black: 298*0+128 >> 8 = 0
  EXPECT_EQ(Rgb({p[0], p[1], p[2]}), Rgb({0, 0, 0}));
  yuvToRgbPixel(235, 128, 128, p);  // white: (298*219+128) >> 8 = 255
  EXPECT_EQ(Rgb({p[0], p[1], p[2]}), Rgb({255, 255, 255}));
  yuvToRgbPixel(126, 128, 128, p);  // grey: (298*110+128) >> 8 = 32908 >> 8 = 128
  EXPECT_EQ(Rgb({p[0], p[1], p[2]}), Rgb({128, 128, 128}));
  // BT.601 red (81, 90, 240): R = (19370+45808+128)>>8 = 255, G = (19370+3800-23296+128)>>8 = 0,
  // B = (19370-19608+128)>>8 < 0 -> 0.
  yuvToRgbPixel(81, 90, 240, p);
  EXPECT_EQ(Rgb({p[0], p[1], p[2]}), Rgb({255, 0, 0}));
  // Y=100, U=150, V=110: c = 298*84+128 = 25160; R = (25160-7362)>>8 = 69;
  // G = (25160-2200+3744)>>8 = 104; B = (25160+11352)>>8 = 142.
  yuvToRgbPixel(100, 150, 110, p);
  EXPECT_EQ(Rgb({p[0], p[1], p[2]}), Rgb({69, 104, 142}));
}

TEST(YuyvToRgb, PairsShareChromaAndStrideIsHonoured) {
  // 2x2 image, driver stride 8 bytes (4 of padding a row).
  const std::vector<std::uint8_t> src = {
      16, 128, 235, 128, 0xEE, 0xEE, 0xEE, 0xEE,  // black, white (neutral chroma)
      81, 90, 100, 240, 0xEE, 0xEE, 0xEE, 0xEE};  // red; Y=100 with the same U,V as red
  std::vector<std::uint8_t> rgb(2 * 2 * 3, 7);
  ASSERT_TRUE(yuyvToRgb(src.data(), src.size(), 8, {rgb.data(), 2, 2, 6}));
  EXPECT_EQ(at(rgb, 2, 0, 0), Rgb({0, 0, 0}));
  EXPECT_EQ(at(rgb, 2, 1, 0), Rgb({255, 255, 255}));
  EXPECT_EQ(at(rgb, 2, 0, 1), Rgb({255, 0, 0}));
  // Y=100, U=90, V=240: c = 25160; R = (25160+45808)>>8 = 277 -> 255; G = (25160+3800-23296)>>8 = 22;
  // B = (25160-19608)>>8 = 21.
  EXPECT_EQ(at(rgb, 2, 1, 1), Rgb({255, 22, 21}));
}

TEST(YuyvToRgb, RefusesShortBuffersAndOddWidths) {
  std::vector<std::uint8_t> src(2 * 2 * 2 - 1, 128), rgb(12);
  EXPECT_FALSE(yuyvToRgb(src.data(), src.size(), 4, {rgb.data(), 2, 2, 6}));
  std::vector<std::uint8_t> src3(3 * 2 * 2, 128), rgb3(3 * 2 * 3);
  EXPECT_FALSE(yuyvToRgb(src3.data(), src3.size(), 6, {rgb3.data(), 3, 2, 9}));
}

TEST(Nv12ToRgb, ChromaPlaneIsSubsampledTwoByTwo) {
  // 2x2 luma (stride 2) then one U,V pair for all four pixels.
  const std::vector<std::uint8_t> src = {16, 235, 126, 81, /*U*/ 128, /*V*/ 128};
  std::vector<std::uint8_t> rgb(12);
  ASSERT_TRUE(nv12ToRgb(src.data(), src.size(), 2, {rgb.data(), 2, 2, 6}));
  EXPECT_EQ(at(rgb, 2, 0, 0), Rgb({0, 0, 0}));
  EXPECT_EQ(at(rgb, 2, 1, 0), Rgb({255, 255, 255}));
  EXPECT_EQ(at(rgb, 2, 0, 1), Rgb({128, 128, 128}));
  // Y=81, neutral chroma: (298*65+128)>>8 = 76.
  EXPECT_EQ(at(rgb, 2, 1, 1), Rgb({76, 76, 76}));
  EXPECT_FALSE(nv12ToRgb(src.data(), src.size() - 1, 2, {rgb.data(), 2, 2, 6}));
}

TEST(Nv12ToRgb, EachChromaPairCoversItsOwnQuad) {
  // 4x2: left quad neutral, right quad red chroma.
  const std::vector<std::uint8_t> src = {81, 81, 81, 81, 81, 81, 81, 81, 128, 128, 90, 240};
  std::vector<std::uint8_t> rgb(4 * 2 * 3);
  ASSERT_TRUE(nv12ToRgb(src.data(), src.size(), 4, {rgb.data(), 4, 2, 12}));
  EXPECT_EQ(at(rgb, 4, 1, 1), Rgb({76, 76, 76}));
  EXPECT_EQ(at(rgb, 4, 2, 0), Rgb({255, 0, 0}));
  EXPECT_EQ(at(rgb, 4, 3, 1), Rgb({255, 0, 0}));
}

TEST(GreyToRgb, ReplicatesLumaUnchanged) {
  const std::vector<std::uint8_t> src = {0, 17, 0xAA, 255, 9, 9};  // 2x2 with stride 3
  std::vector<std::uint8_t> rgb(12);
  ASSERT_TRUE(greyToRgb(src.data(), src.size(), 3, {rgb.data(), 2, 2, 6}));
  EXPECT_EQ(at(rgb, 2, 1, 0), Rgb({17, 17, 17}));
  EXPECT_EQ(at(rgb, 2, 0, 1), Rgb({255, 255, 255}));
  EXPECT_EQ(at(rgb, 2, 1, 1), Rgb({9, 9, 9}));
}

TEST(Rgb24ToRgb, CopiesAndBgrSwaps) {
  const std::vector<std::uint8_t> src = {1, 2, 3, 4, 5, 6};
  std::vector<std::uint8_t> rgb(6);
  ASSERT_TRUE(rgb24ToRgb(src.data(), src.size(), 6, {rgb.data(), 2, 1, 6}));
  EXPECT_EQ(rgb, src);
  ASSERT_TRUE(bgr24ToRgb(src.data(), src.size(), 6, {rgb.data(), 2, 1, 6}));
  EXPECT_EQ(rgb, (std::vector<std::uint8_t>{3, 2, 1, 6, 5, 4}));
}

}  // namespace
}  // namespace chromocap::platform
