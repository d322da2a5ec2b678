#include "chromocap/white_balance.h"

#include <gtest/gtest.h>

#include <array>
#include <random>

namespace chromocap {
namespace {

// A known illuminant (a warm cast with some cross-talk) is recovered from ten matched colours.
TEST(WhiteBalance, RecoversTheMatrixThatMapsObservedToModelColours) {
  Mat3f truth;
  truth << 0.8f, 0.05f, 0.0f, 0.02f, 1.0f, 0.03f, 0.0f, 0.1f, 1.6f;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(20.0f, 235.0f);
  std::array<Vec3f, 10> observed, model;
  std::array<float, 10> weights;
  for (std::size_t k = 0; k < observed.size(); ++k) {
    observed[k] = Vec3f(u(rng), u(rng), u(rng));
    model[k] = truth * observed[k];
    weights[k] = 1.0f + static_cast<float>(k);
  }
  Mat3f w = Mat3f::Identity();
  ASSERT_TRUE(solveWhiteBalance(observed, model, weights, w));
  EXPECT_LT((w - truth).norm(), 1e-4f);
}

// Pairs that do not span RGB (all greys) leave W untouched rather than inventing a solution.
TEST(WhiteBalance, RefusesColoursThatDoNotSpanRgb) {
  std::array<Vec3f, 4> observed{Vec3f(10, 10, 10), Vec3f(50, 50, 50), Vec3f(90, 90, 90),
                                Vec3f(200, 200, 200)};
  std::array<Vec3f, 4> model = observed;
  std::array<float, 4> weights{1, 1, 1, 1};
  Mat3f w = 2.0f * Mat3f::Identity();
  EXPECT_FALSE(solveWhiteBalance(observed, model, weights, w));
  EXPECT_EQ(w, 2.0f * Mat3f::Identity());
  EXPECT_FALSE(solveWhiteBalance(std::span(observed).first(2), std::span(model).first(2),
                                 std::span(weights).first(2), w));
}

}  // namespace
}  // namespace chromocap
