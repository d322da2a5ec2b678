// The chart model file and fitting it from labelled photographs (§3.1's scribbles).
#include "chart_model_text.h"
#include "chart_sources.h"

#include "chromocap/platform/png_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace chromocap::garment {
namespace {

TEST(ChartModelText, RoundTripsExactly) {
  Result<ChartModel> m = simulateChartModel(*findChartIlluminant("led"), ChartSimulation{});
  ASSERT_TRUE(m);
  Result<ChartModel> back = parseChartModel(formatChartModel(*m), "chart.model");
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->source, "simulated led");
  ASSERT_EQ(back->hues.size(), m->hues.size());
  for (std::size_t i = 0; i < m->hues.size(); ++i) {
    EXPECT_EQ(back->hues[i].mean, m->hues[i].mean);
    EXPECT_EQ(back->hues[i].covariance, m->hues[i].covariance);
  }
}

TEST(ChartModelText, ErrorsNameTheLine) {
  const char* missing = "chromocap-chart-model 1\nhue 0 mean 0.5 0.2 covariance 1e-4 0 1e-4\nhue 2 mean 0.2 0.5 covariance 1e-4 0 1e-4\n";
  Result<ChartModel> m = parseChartModel(missing, "c.model");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.message(), "c.model: hue 1 missing (2 hues must be 0..1)");
  const char* notPd = "chromocap-chart-model 1\nhue 0 mean 0.5 0.2 covariance 1e-4 1 1e-4\n";
  m = parseChartModel(notPd, "c.model");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.message(), "c.model:2: hue 0: covariance is not positive definite");
  m = parseChartModel("chromocap-garment 1\n", "c.model");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.message(), "c.model:1: expected 'chromocap-chart-model 1'");
}

class ChartPhotos : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("chromocap-chart-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(ChartPhotos, FitsEachMarkedPatch) {
  // A 4-hue chart photographed as four vertical stripes with mild noise; labels mark the
  // middle of each stripe.
  RgbImage photo(40, 20), labels(40, 20);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 40; ++x) {
      const RgbSample c = chartHueSrgb(x / 10, 4);
      std::uint8_t* p = photo.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::clamp(c[static_cast<std::size_t>(k)] * 0.8 + ((x * 7 + y * 3) % 5), 0.0, 255.0));
      labels.pixel(x, y)[0] = (x % 10 >= 2 && x % 10 < 8) ? static_cast<std::uint8_t>(1 + x / 10) : 0;
    }
  ASSERT_TRUE(platform::writePng(path("photo.png"), photo.view()));
  ASSERT_TRUE(platform::writePng(path("labels.png"), labels.view()));
  Result<ChartModel> m = fitChartFromPhotos({path("photo.png")}, {path("labels.png")}, 4);
  ASSERT_TRUE(m) << m.message();
  ASSERT_EQ(m->hues.size(), 4u);
  EXPECT_GT(m->hues[0].mean.x(), 0.9);  // red
  EXPECT_GT(m->hues[1].mean.y(), 0.4);  // 90 degrees: yellow-green
  const DistanceMatrix d = chartDistances(*m);
  EXPECT_GT(d.at(0, 2), 10.0);
}

TEST_F(ChartPhotos, RefusesAPhotoWithoutMarks) {
  RgbImage photo(8, 8), labels(8, 8);
  ASSERT_TRUE(platform::writePng(path("p.png"), photo.view()));
  ASSERT_TRUE(platform::writePng(path("l.png"), labels.view()));
  Result<ChartModel> m = fitChartFromPhotos({path("p.png")}, {path("l.png")}, 36);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.message(), path("l.png") + ": no marked patches (every label is 0)");
  m = fitChartFromPhotos({path("p.png")}, {}, 36);
  ASSERT_FALSE(m);
  RgbImage small(4, 4);
  ASSERT_TRUE(platform::writePng(path("s.png"), small.view()));
  m = fitChartFromPhotos({path("p.png")}, {path("s.png")}, 36);
  ASSERT_FALSE(m);
  EXPECT_NE(m.message().find("s.png: 4x4 labels for a 8x8 photo"), std::string::npos) << m.message();
}

}  // namespace
}  // namespace chromocap::garment
