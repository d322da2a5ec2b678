#include "chromocap/tiny_distance.h"

#include "vision_test_util.h"

#include <gtest/gtest.h>

namespace chromocap {
namespace {

using testing::SplitMix;

struct Entry {
  TinyImage image;
  TinyDistanceField field;
};

Entry entry(const TinyImage& t) {
  Entry e{t, {}};
  computeDistanceField(t, e.field);
  return e;
}

std::uint32_t distance(const Entry& a, const Entry& b) {
  return tinyDistance(a.image, a.field, b.image, b.field);
}

// A tiny "hand": palm of two colours and three fingers of their own colours.
TinyImage handShape(int dx, int dy) {
  TinyImage t;
  const auto put = [&](int x0, int y0, int x1, int y1, std::uint8_t id) {
    for (int y = y0 + dy; y < y1 + dy; ++y) {
      for (int x = x0 + dx; x < x1 + dx; ++x) {
        if (x >= 0 && x < kTinySize && y >= 0 && y < kTinySize) t.at(x, y) = id;
      }
    }
  };
  put(10, 20, 20, 34, 1);
  put(20, 20, 30, 34, 2);
  put(11, 6, 14, 20, 5);
  put(18, 4, 21, 20, 6);
  put(25, 7, 28, 20, 7);
  return t;
}

TEST(SqrtQ8, IsTheRoundedSquareRootInQ8) {
  EXPECT_EQ(sqrtQ8(0), 0u);
  EXPECT_EQ(sqrtQ8(1), kTinyDistanceOne);
  EXPECT_EQ(sqrtQ8(2), 362u);  // 362.039
  EXPECT_EQ(sqrtQ8(25), 5 * kTinyDistanceOne);
  EXPECT_EQ(sqrtQ8(kDistanceCapSquared), kDistanceCap * kTinyDistanceOne);
  for (std::uint16_t s = 0; s <= kDistanceCapSquared; ++s) {
    EXPECT_NEAR(static_cast<double>(sqrtQ8(s)), 256.0 * std::sqrt(static_cast<double>(s)), 0.5) << s;
  }
  EXPECT_FLOAT_EQ(tinyDistanceToPixels(3 * kTinyDistanceOne / 2), 1.5f);
}

TEST(TinyDistance, IsZeroForIdenticalImagesAndSymmetric) {
  SplitMix rng(1);
  for (int i = 0; i < 50; ++i) {
    const Entry a = entry(testing::randomTiny(rng, 1 + rng.below(20)));
    const Entry b = entry(testing::randomTiny(rng, 1 + rng.below(20)));
    EXPECT_EQ(distance(a, a), 0u);
    EXPECT_EQ(distance(a, b), distance(b, a));
    EXPECT_EQ(distance(a, b), tinyDivergence(a.image, b.field) + tinyDivergence(b.image, a.field));
    EXPECT_LE(distance(a, b), 2 * kDistanceCap * kTinyDistanceOne);
    if (!(a.image == b.image)) {
      EXPECT_GT(distance(a, b), 0u);
    }
  }
}

TEST(TinyDistance, DivergenceIsTheMeanDistanceToTheSameColour) {
  TinyImage a, b;
  a.at(0, 0) = 3;
  a.at(10, 10) = 3;
  b.at(3, 4) = 3;   // 5 px from a's first pixel, sqrt(49 + 36) from its second
  b.at(20, 20) = 8;  // another colour: invisible to a's pixels
  const Entry ea = entry(a), eb = entry(b);
  const std::uint32_t expected = (5 * kTinyDistanceOne + sqrtQ8(85) + 1) / 2;
  EXPECT_EQ(tinyDivergence(a, eb.field), expected);
  // b -> a: colour 3 is 5 px from (0,0); colour 8 is absent from a: the cap.
  EXPECT_EQ(tinyDivergence(b, ea.field), (5 + kDistanceCap) * kTinyDistanceOne / 2);
}

TEST(TinyDistance, GrowsAsAShapeShiftsByOneTwoThreePixels) {
  const Entry base = entry(handShape(0, 0));
  for (const auto& [ux, uy] : std::vector<std::pair<int, int>>{{1, 0}, {0, 1}, {-1, 0}, {1, 1}}) {
    std::uint32_t previous = 0;
    for (int k = 1; k <= 3; ++k) {
      const std::uint32_t d = distance(base, entry(handShape(k * ux, k * uy)));
      EXPECT_GT(d, previous) << "shift " << k << " along " << ux << "," << uy;
      previous = d;
    }
  }
}

TEST(TinyDistance, AColourSwapCostsMoreThanAOnePixelShift) {
  const Entry base = entry(handShape(0, 0));
  TinyImage swapped = handShape(0, 0);
  for (auto& id : swapped.ids) id = id == 5 ? 6 : id == 6 ? 5 : id;  // two fingers swap colours
  const std::uint32_t swap = distance(base, entry(swapped));
  EXPECT_GT(swap, distance(base, entry(handShape(1, 0))));
  EXPECT_GT(swap, distance(base, entry(handShape(0, 1))));
}

TEST(TinyDistance, AnEmptyImagePaysTheCapOnlyThroughTheOtherSide) {
  const Entry empty = entry(TinyImage{});
  const Entry hand = entry(handShape(0, 0));
  EXPECT_EQ(distance(empty, empty), 0u);
  EXPECT_EQ(tinyDivergence(empty.image, hand.field), 0u);
  EXPECT_EQ(distance(empty, hand), kDistanceCap * kTinyDistanceOne);
}

TEST(TinyL2Distance, CountsDifferingPixelsAndSaturatesWhereHausdorffKeepsGrowing) {
  const TinyImage a = handShape(0, 0);
  EXPECT_EQ(tinyL2Distance(a, a), 0u);
  TinyImage b = a;
  b.at(0, 0) = 9;
  b.at(12, 25) = 4;
  EXPECT_EQ(tinyL2Distance(a, b), 2 * kTinyDistanceOne);
  EXPECT_EQ(tinyL2Distance(b, a), tinyL2Distance(a, b));
  // A 3-px finger shifted by 4 and by 8 px no longer overlaps itself: L2 is the same, the
  // Hausdorff-like distance still orders the two (the reason §4.1.3 prefers it).
  TinyImage bar, near, far;
  for (int y = 5; y < 35; ++y) {
    for (int x = 0; x < 3; ++x) {
      bar.at(10 + x, y) = 5;
      near.at(14 + x, y) = 5;
      far.at(18 + x, y) = 5;
    }
  }
  EXPECT_EQ(tinyL2Distance(bar, near), tinyL2Distance(bar, far));
  const Entry eb = entry(bar);
  EXPECT_LT(distance(eb, entry(near)), distance(eb, entry(far)));
}

}  // namespace
}  // namespace chromocap
