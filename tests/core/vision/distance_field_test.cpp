#include "chromocap/distance_field.h"

#include "vision_test_util.h"

#include <gtest/gtest.h>

namespace chromocap {
namespace {

using testing::SplitMix;

// Brute force: the nearest pixel of each colour by scanning every pixel.
std::uint16_t bruteForce(const TinyImage& t, int colour, int x, int y) {
  int best = kDistanceCapSquared;
  for (int v = 0; v < kTinySize; ++v) {
    for (int u = 0; u < kTinySize; ++u) {
      if (t.at(u, v) == colour) best = std::min(best, (u - x) * (u - x) + (v - y) * (v - y));
    }
  }
  return static_cast<std::uint16_t>(best);
}

void expectEqualsBruteForce(const TinyImage& t) {
  TinyDistanceField field;
  computeDistanceField(t, field);
  for (int c = 1; c <= kColourCount; ++c) {
    for (int y = 0; y < kTinySize; ++y) {
      for (int x = 0; x < kTinySize; ++x) {
        ASSERT_EQ(field.at(c, x, y), bruteForce(t, c, x, y)) << "colour " << c << " at " << x << "," << y;
      }
    }
  }
}

TEST(DistanceField, EqualsBruteForceOnRandomShapes) {
  SplitMix rng(42);
  for (int i = 0; i < 60; ++i) expectEqualsBruteForce(testing::randomTiny(rng, 1 + rng.below(25)));
}

TEST(DistanceField, EqualsBruteForceOnSparseAndDenseNoise) {
  SplitMix rng(43);
  for (const int percent : {1, 2, 5, 20, 60, 100}) {
    for (int i = 0; i < 8; ++i) expectEqualsBruteForce(testing::sparseTiny(rng, percent));
  }
}

TEST(DistanceField, SinglePixelGivesExactSquaredDistancesCappedAtTheCap) {
  TinyImage t;
  t.at(0, 0) = 4;
  TinyDistanceField field;
  computeDistanceField(t, field);
  EXPECT_EQ(field.at(4, 0, 0), 0);
  EXPECT_EQ(field.at(4, 3, 4), 25);
  EXPECT_EQ(field.at(4, 19, 0), 361);
  EXPECT_EQ(field.at(4, 12, 16), kDistanceCapSquared);  // exactly 20
  EXPECT_EQ(field.at(4, 39, 39), kDistanceCapSquared);  // capped
  EXPECT_EQ(field.at(5, 0, 0), kDistanceCapSquared);    // absent colour
}

}  // namespace
}  // namespace chromocap
