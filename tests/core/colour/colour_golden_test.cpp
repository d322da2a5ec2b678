// Bit-exactness across architectures of the colour stages: checksums of the classification
// table, the distance table, a region classification and a pose-assisted classification. The
// constants were recorded on x86-64; the same test runs under qemu-user on aarch64 and armhf.
// The frame is generated with integer arithmetic only, so it is identical everywhere.
#include "chromocap/colour_classifier.h"
#include "chromocap/pose_assisted_classifier.h"

#include "colour_test_util.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

namespace chromocap {
namespace {

using testing::SplitMix;

class Fnv {
 public:
  void add(std::uint8_t v) { hash_ = (hash_ ^ v) * 0x100000001B3ull; }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

struct Golden {
  Image<std::uint8_t> patches{200, 160}, predicted{200, 160};
  RgbImage frame{200, 160};
  Golden() {
    testing::drawPatchHand(patches, 110, 95, 60);
    testing::drawPatchHand(predicted, 112, 94, 58);
    SplitMix rng(77);
    for (int y = 0; y < 160; ++y) {
      for (int x = 0; x < 200; ++x) {
        const std::uint8_t p = patches.at(x, y);
        for (int ch = 0; ch < 3; ++ch) {
          const int base = p == 0 ? 40 + rng.below(160)
                                  : testing::kTestPalette[defaultGlove().patchColour[p - 1u] - 1u][static_cast<std::size_t>(ch)] *
                                        (ch == 2 ? 180 : 230) / 256;
          frame.pixel(x, y)[ch] = static_cast<std::uint8_t>(std::clamp(base + rng.below(17) - 8, 0, 255));
        }
      }
    }
  }
};

WhiteBalanceQ12 goldenW() {
  WhiteBalanceQ12 w;
  w.m = {4500, 60, -20, 30, 4600, 10, -15, 40, 5800};
  return w;
}

TEST(ColourGolden, TablesAndClassificationsAreBitIdenticalEverywhere) {
  const ColourModel model = testing::paletteModel(6.0f);
  ColourClassifier classifier(model, 256);
  Result<PoseAssistedClassifier> pac = PoseAssistedClassifier::create(model, defaultGlove());
  ASSERT_TRUE(pac.isOk());
  Fnv lut, distances, region, refined;
  constexpr int kBins = 1 << kColourLutBits;
  for (int r = 0; r < kBins; ++r) {
    for (int g = 0; g < kBins; ++g) {
      for (int b = 0; b < kBins; ++b) {
        const std::uint8_t rgb[3] = {static_cast<std::uint8_t>(r * 8), static_cast<std::uint8_t>(g * 8), static_cast<std::uint8_t>(b * 8)};
        lut.add(classifier.lookup(rgb));
        const std::uint8_t* d = pac->distances(rgb);
        for (int k = 0; k < kColourCount; ++k) distances.add(d[k]);
      }
    }
  }
  const Golden scene;
  const ImageRegion roi{20, 5, 190, 155};
  Image<std::uint8_t> ids(roi.width(), roi.height()), colours(roi.width(), roi.height()), labels(roi.width(), roi.height());
  const RegionClassification c = classifier.classifyRegion(scene.frame.view(), roi, goldenW(), {}, ids.view());
  const PoseAssistedStats s = pac->classify({scene.frame.view(), roi, goldenW(), std::as_const(scene.predicted).view(), 120.0f, {}},
                                            {colours.view(), labels.view()});
  for (int y = 0; y < roi.height(); ++y) {
    for (int x = 0; x < roi.width(); ++x) {
      region.add(ids.at(x, y));
      refined.add(colours.at(x, y));
      refined.add(labels.at(x, y));
    }
  }
  std::printf("lut %016llx distances %016llx region %016llx refined %016llx glove %d classified %d\n",
              static_cast<unsigned long long>(lut.value()), static_cast<unsigned long long>(distances.value()),
              static_cast<unsigned long long>(region.value()), static_cast<unsigned long long>(refined.value()),
              c.glovePixels, s.classified);
  EXPECT_GT(c.glovePixels, 3000);  // the frame exercises the glove colours
  EXPECT_EQ(lut.value(), 0xd105f5d76fd14debull);
  EXPECT_EQ(distances.value(), 0xb88d0ae0e11ac691ull);
  EXPECT_EQ(region.value(), 0xf82586b30573955bull);
  EXPECT_EQ(refined.value(), 0xecf48a6a296410e4ull);
}

}  // namespace
}  // namespace chromocap
