#include "chromocap/white_balance.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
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

namespace chromocap {
namespace {

// The fixed-point W applied per pixel: round(W I) with W in 1/4096, saturated to 0..255.
TEST(WhiteBalanceQ12, AppliesRoundsAndSaturates) {
  EXPECT_TRUE(WhiteBalanceQ12::fromMatrix(Mat3f::Identity()).isIdentity());
  Mat3f w;
  w << 2.0f, 0.0f, 0.0f, -0.5f, 1.0f, 0.0f, 0.1f, 0.2f, 0.3f;
  const WhiteBalanceQ12 q = WhiteBalanceQ12::fromMatrix(w);
  EXPECT_LT((q.toMatrix() - w).cwiseAbs().maxCoeff(), 1.0f / 8192.0f + 1e-7f);
  const std::uint8_t in[3] = {200, 60, 101};
  std::uint8_t out[3];
  q.apply(in, out);
  EXPECT_EQ(out[0], 255);  // 400 saturates
  EXPECT_EQ(out[1], 0);    // -40 saturates
  EXPECT_EQ(out[2], 62);   // 20 + 12 + 30.3 = 62.3
  int r = 0, g = 0, b = 0;
  const WhiteBalanceKernel kernel(q);
  kernel(in, r, g, b);
  EXPECT_EQ(r, out[0]);
  EXPECT_EQ(g, out[1]);
  EXPECT_EQ(b, out[2]);
  // Entries beyond the gain limit and non-finite entries are clamped, never overflow.
  Mat3f wild = Mat3f::Constant(1e9f);
  wild(1, 1) = std::numeric_limits<float>::quiet_NaN();
  const WhiteBalanceQ12 c = WhiteBalanceQ12::fromMatrix(wild);
  EXPECT_EQ(c.m[0], static_cast<std::int32_t>(kMaxWhiteBalanceGain * 4096));
  EXPECT_EQ(c.m[4], 0);
  const std::uint8_t white[3] = {255, 255, 255};
  c.apply(white, out);
  EXPECT_EQ(out[0], 255);
}

}  // namespace
}  // namespace chromocap
