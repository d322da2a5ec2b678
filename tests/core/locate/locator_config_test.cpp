// HistogramLocatorConfig validation names the field; classificationRegion and
// searchRegionAround clip to the frame.
#include "chromocap/histogram_locator.h"

#include <gtest/gtest.h>

#include <string>

namespace chromocap {
namespace {

std::string refusal(const HistogramLocatorConfig& c, int w = 640, int h = 480) {
  const Status s = validateHistogramLocatorConfig(c, w, h);
  return s ? std::string() : s.message();
}

TEST(HistogramLocatorConfig, DefaultsAreValidAndGiveSixScales) {
  EXPECT_EQ(refusal(HistogramLocatorConfig{}), "");
  auto l = HistogramLocator::create(HistogramLocatorConfig{}, 640, 480);
  ASSERT_TRUE(l) << l.message();
  ASSERT_EQ(l->scaleCells().size(), 6u);
  EXPECT_EQ(l->scaleCells()[0], 16);  // 0.2 x 480 = 96 px
  EXPECT_EQ(l->scaleCells()[5], 58);  // 0.72 x 480 = 346 px -> 348 px
}

TEST(HistogramLocatorConfig, RefusalsNameTheField) {
  const auto expectField = [](HistogramLocatorConfig c, const std::string& field, int w = 640, int h = 480) {
    const std::string m = refusal(c, w, h);
    EXPECT_NE(m.find("HistogramLocatorConfig." + field), std::string::npos) << field << ": " << m;
    EXPECT_FALSE(HistogramLocator::create(c, w, h));
  };
  HistogramLocatorConfig c;
  c.scales = {};
  expectField(c, "scales");
  c.scales = {0.2f, 0.2f};
  expectField(c, "scales[1]");
  c.scales = {0.3f, 1.5f};
  expectField(c, "scales[1]");
  c.scales = {0.2f, -0.1f};
  expectField(c, "scales[1]");
  c = {};
  c.scales = {0.5f, 0.99f};  // 475 px: more than 65535 samples at stride 1
  c.sampleStride = 1;
  expectField(c, "scales[1]");
  c = {};  // 1920 x 1080: 777 px windows hold too many samples at cell 6, stride 2
  EXPECT_NE(refusal(c, 1920, 1080).find("scales[4] must be small enough for fewer than 65536 samples a window "
                                        "(raise sampleStride)"),
            std::string::npos)
      << refusal(c, 1920, 1080);
  c.cellSize = 12;
  c.sampleStride = 4;
  EXPECT_EQ(refusal(c, 1920, 1080), "");
  c = {};
  c.cellSize = 1;
  expectField(c, "cellSize");
  c = {};
  c.sampleStride = 4;  // does not divide 6
  expectField(c, "sampleStride");
  c = {};
  c.peakCap = 0.0f;
  expectField(c, "peakCap");
  c = {};
  c.sigmaFraction = 1.5f;
  expectField(c, "sigmaFraction");
  c = {};
  c.minIntensitySum = 800;
  expectField(c, "minIntensitySum");
  c = {};
  c.clipLevel = 0;
  expectField(c, "clipLevel");
  c = {};
  c.minUniformity = 0.8f;  // above fullUniformity (0.75)
  expectField(c, "fullUniformity");
  EXPECT_FALSE(HistogramLocator::create(HistogramLocatorConfig{}, 0, 480));
}

TEST(LocatorRegions, ClassificationRegionIsTheGrownWindowClipped) {
  LocatorResult r;
  r.found = true;
  r.centreX = 99.5f;  // pixels 50..149: side 100
  r.centreY = 199.5f;
  r.side = 100.0f;
  EXPECT_EQ(classificationRegion(r, 1.0f, 640, 480), (ImageRegion{50, 150, 150, 250}));
  EXPECT_EQ(classificationRegion(r, 3.0f, 640, 480), (ImageRegion{0, 50, 250, 350}));
  EXPECT_EQ(classificationRegion(r, 3.0f, 200, 300), (ImageRegion{0, 50, 200, 300}));
  r.found = false;
  EXPECT_TRUE(classificationRegion(r, 3.0f, 640, 480).empty());
}

TEST(LocatorRegions, SearchRegionAroundThePreviousCrop) {
  const ImageRegion crop{100, 100, 300, 250};  // 200 x 150, centre (199.5, 174.5)
  EXPECT_EQ(searchRegionAround(crop, 1.5f, 640, 480), (ImageRegion{50, 25, 350, 325}));
  EXPECT_EQ(searchRegionAround(crop, 4.0f, 640, 480), (ImageRegion{0, 0, 600, 480}));
  EXPECT_EQ(searchRegionAround(ImageRegion{}, 1.5f, 640, 480), ImageRegion::whole(640, 480));
}

}  // namespace
}  // namespace chromocap
