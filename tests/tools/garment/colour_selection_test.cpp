// §3.1: the measured chart model and the exact max-min colour selection.
#include "colour_selection.h"
#include "hue_chart.h"

#include <gtest/gtest.h>

#include <random>

namespace chromocap::garment {
namespace {

TEST(HueChart, NominalHuesAreSaturatedAndTenDegreesApart) {
  EXPECT_EQ(chartHueSrgb(0), (RgbSample{255, 0, 0}));
  EXPECT_EQ(chartHueSrgb(12), (RgbSample{0, 255, 0}));   // 120 degrees
  EXPECT_EQ(chartHueSrgb(24), (RgbSample{0, 0, 255}));   // 240 degrees
  EXPECT_EQ(chartHueSrgb(3), (RgbSample{255, 128, 0}));  // 30 degrees
  EXPECT_DOUBLE_EQ(chartHueDegrees(35), 350.0);
}

TEST(HueChart, SimulatedMeasurementOrdersHuesAroundTheWhitePoint) {
  for (const ChartIlluminant& light : chartIlluminants()) {
    Result<ChartModel> m = simulateChartModel(light, ChartSimulation{});
    ASSERT_TRUE(m) << m.message();
    ASSERT_EQ(m->hues.size(), 36u);
    // The chromaticity angle around white (1/3, 1/3) increases monotonically with hue (modulo
    // a turn): the camera sees the hue circle in order, white balanced.
    double previous = 0, turned = 0;
    for (int h = 0; h < 36; ++h) {
      const Eigen::Vector2d d = m->hues[static_cast<std::size_t>(h)].mean - Eigen::Vector2d(1.0 / 3, 1.0 / 3);
      double a = std::atan2(d.y(), d.x());
      if (h > 0) {
        double step = a - previous;
        while (step > M_PI) step -= 2 * M_PI;
        while (step < -M_PI) step += 2 * M_PI;
        EXPECT_GT(std::abs(step), 0.01) << light.name << " hue " << h;
        turned += step;
      }
      previous = a;
    }
    EXPECT_GT(std::abs(turned), 5.0) << light.name;  // nearly a full turn over 35 steps
  }
}

TEST(HueChart, FitNamesTheHueWithTooFewPixels) {
  std::vector<std::vector<RgbSample>> perHue(3, std::vector<RgbSample>(20, RgbSample{200, 10, 10}));
  perHue[1].resize(3);
  Result<ChartModel> m = fitChartModel(perHue, "chart.png");
  ASSERT_FALSE(m);
  EXPECT_NE(m.message().find("chart.png: hue 1"), std::string::npos) << m.message();
}

TEST(ColourDistance, EqualCovariancesGiveTheMahalanobisDistance) {
  ChromaGaussian a, b;
  a.covariance = b.covariance = Eigen::Matrix2d::Identity() * 0.04;  // sigma 0.2
  b.mean = Eigen::Vector2d(0.6, 0.8);                                 // |d| = 1 = 5 sigma
  EXPECT_NEAR(colourDistance(a, b), 5.0, 1e-9);
  EXPECT_NEAR(colourDistance(b, a), 5.0, 1e-9);
}

DistanceMatrix randomMatrix(int n, std::uint64_t seed, bool fewLevels) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(1.0, 30.0);
  DistanceMatrix m;
  m.n = n;
  m.d.assign(static_cast<std::size_t>(n * n), 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      double v = u(rng);
      if (fewLevels) v = std::floor(v / 6.0);  // many ties
      m.d[static_cast<std::size_t>(i * n + j)] = m.d[static_cast<std::size_t>(j * n + i)] = v;
    }
  return m;
}

TEST(ColourSelection, MatchesBruteForceOnSmallCharts) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int n = 14 + static_cast<int>(seed % 5);  // 14..18 colours
    const int k = 3 + static_cast<int>(seed % 5);   // choose 3..7
    const DistanceMatrix m = randomMatrix(n, seed, seed % 3 == 0);
    Result<Selection> fast = selectColours(m, k);
    Result<Selection> brute = bruteForceSelection(m, k);
    ASSERT_TRUE(fast && brute);
    EXPECT_EQ(fast->separation, brute->separation) << "n " << n << " k " << k << " seed " << seed;
    ASSERT_EQ(fast->members.size(), static_cast<std::size_t>(k));
    EXPECT_EQ(scoreSubset(m, fast->members).separation, fast->separation);
  }
}

TEST(ColourSelection, MatchesBruteForceOnAMeasuredChartOfEighteenHues) {
  ChartSimulation sim;
  sim.hueCount = 18;
  Result<ChartModel> chart = simulateChartModel(*findChartIlluminant("tungsten"), sim);
  ASSERT_TRUE(chart) << chart.message();
  const DistanceMatrix m = chartDistances(*chart);
  Result<Selection> fast = selectColours(m, 6);
  Result<Selection> brute = bruteForceSelection(m, 6);
  ASSERT_TRUE(fast && brute);
  EXPECT_EQ(fast->separation, brute->separation);
  EXPECT_EQ(brute->nodes, 18564u);  // C(18, 6): every subset was scored
}

TEST(ColourSelection, ChoosesTenOfThirtySixQuickly) {
  Result<ChartModel> chart = simulateChartModel(*findChartIlluminant("daylight"), ChartSimulation{});
  ASSERT_TRUE(chart);
  const DistanceMatrix m = chartDistances(*chart);
  Result<Selection> s = selectColours(m, 10);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->members.size(), 10u);
  // No 10-subset does better: any subset containing a closer pair is worse by definition, and
  // a random sample of subsets never beats the optimum.
  std::mt19937_64 rng(5);
  for (int t = 0; t < 20000; ++t) {
    std::vector<int> all(36);
    for (int i = 0; i < 36; ++i) all[static_cast<std::size_t>(i)] = i;
    std::shuffle(all.begin(), all.end(), rng);
    all.resize(10);
    EXPECT_LE(scoreSubset(m, all).separation, s->separation);
  }
}

TEST(ColourSelection, RefusesImpossibleRequests) {
  const DistanceMatrix m = randomMatrix(8, 1, false);
  EXPECT_FALSE(selectColours(m, 9));
  EXPECT_FALSE(selectColours(m, 1));
}

}  // namespace
}  // namespace chromocap::garment
