// Printable patterns: the PDF is rendered by poppler's pdftoppm and checked for content and for
// the scale bar's length; the SVG declares the page in absolute units; the unfolded patches keep
// the lengths of the mesh.
#include "hue_chart.h"
#include "patch_unfold.h"
#include "pattern.h"

#include "chromocap/platform/png_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace chromocap::garment {
namespace {

constexpr int kDpi = 100;

class Pattern : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("chromocap-pattern-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  RgbImage rasterise(const std::string& pdf) {
    const std::string cmd = "'" + std::string(CHROMOCAP_PDFTOPPM) + "' -r " + std::to_string(kDpi) +
                            " -png -singlefile '" + pdf + "' '" + path("page") + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    Result<RgbImage> png = platform::readPng(path("page.png"));
    EXPECT_TRUE(png) << png.message();
    return png ? std::move(*png) : RgbImage();
  }

  // The longest horizontal run of black pixels: the scale bar (text and ticks are shorter).
  static int longestBlackRun(const RgbImage& image) {
    int best = 0;
    for (int y = 0; y < image.height(); ++y) {
      int run = 0;
      for (int x = 0; x < image.width(); ++x) {
        const std::uint8_t* p = image.view().pixel(x, y);
        run = (p[0] < 60 && p[1] < 60 && p[2] < 60) ? run + 1 : 0;
        best = std::max(best, run);
      }
    }
    return best;
  }

  static int pixelsNear(const RgbImage& image, const RgbSample& c) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const std::uint8_t* p = image.view().pixel(x, y);
        if (std::abs(p[0] - c[0]) + std::abs(p[1] - c[1]) + std::abs(p[2] - c[2]) < 30) ++n;
      }
    return n;
  }

  std::filesystem::path dir_;
};

TEST_F(Pattern, ChartPdfHasEveryHueAndA100mmScaleBar) {
  ASSERT_TRUE(writeChartPattern(path("chart.pdf"), {}));
  const RgbImage page = rasterise(path("chart.pdf"));
  ASSERT_GT(page.width(), 0);
  EXPECT_NEAR(page.width(), 210.0 / 25.4 * kDpi, 2);  // A4 at true size
  EXPECT_NEAR(longestBlackRun(page), kScaleBarMm / 25.4 * kDpi, 3);
  // A 30 mm cell is ~118 px on a side: every hue covers thousands of pixels.
  for (int h = 0; h < 36; ++h) EXPECT_GT(pixelsNear(page, chartHueSrgb(h)), 5000) << "hue " << h;
}

TEST_F(Pattern, GlovePdfShowsEveryColourAtTrueScale) {
  const HandModel model = HandModel::create();
  ASSERT_TRUE(writeGlovePattern(path("glove.pdf"), model, defaultGlove()));
  const RgbImage page = rasterise(path("glove.pdf"));
  ASSERT_GT(page.width(), 0);
  EXPECT_NEAR(page.width(), 297.0 / 25.4 * kDpi, 2);
  EXPECT_NEAR(longestBlackRun(page), kScaleBarMm / 25.4 * kDpi, 3);
  for (int c = 0; c < kColourCount; ++c)
    EXPECT_GT(pixelsNear(page, defaultGlove().albedo[static_cast<std::size_t>(c)]), 2000) << "colour " << c + 1;
}

TEST_F(Pattern, SvgUsesAbsoluteUnits) {
  ASSERT_TRUE(writeChartPattern(path("chart.svg"), {}));
  std::ifstream in(path("chart.svg"));
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("<svg"), std::string::npos);
  EXPECT_NE(s.str().find("width=\"595.275591pt\""), std::string::npos) << s.str().substr(0, 400);
}

TEST_F(Pattern, RefusesUnknownFormatsAndSizes) {
  Status s = writeChartPattern(path("chart.png"), {});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), path("chart.png") + ": the pattern's format comes from its extension: .pdf or .svg");
  EXPECT_FALSE(writeChartPattern(path("big.pdf"), {36, 250.0}));
  EXPECT_FALSE(std::filesystem::exists(path("big.pdf")));
}

TEST(PatchUnfold, KeepsLengthsAlongTheFinger) {
  const HandModel model = HandModel::create();
  const auto patches = unfoldPatches(model);
  for (const FlatPatch& p : patches) EXPECT_FALSE(p.triangles.empty()) << "patch " << p.patch;
  // The index fingertip patch is about as long as the distal phalanx plus part of the middle
  // one, and its unrolled width about the finger's circumference.
  const FlatPatch& tip = patches[2];
  const FingerChain& index = model.finger(1);
  const Vec2d size = tip.max - tip.min;
  EXPECT_GT(size.y(), index.length[2]);
  EXPECT_LT(size.y(), index.length[1] + index.length[2] + index.radius[3] + 1);
  EXPECT_NEAR(size.x(), 2 * M_PI * index.radius[2], 0.35 * 2 * M_PI * index.radius[2]);
}

}  // namespace
}  // namespace chromocap::garment
