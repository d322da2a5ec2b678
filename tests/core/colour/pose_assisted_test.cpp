// §5.3.3 pose-assisted classification: the labelled distance transform against brute force,
// the refined classifier against the plain one where colours are confusable (Figure 5-7's
// correct / incorrect rates), and the patch labels of classified pixels.
#include "chromocap/colour_classifier.h"
#include "chromocap/labelled_distance.h"
#include "chromocap/pose_assisted_classifier.h"

#include "colour_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace chromocap {
namespace {

using testing::SplitMix;

TEST(LabelledDistanceTransform, MatchesBruteForceDistancesAndLabelsANearestSite) {
  LabelledDistanceTransform transform(64);
  SplitMix rng(23);
  for (int trial = 0; trial < 80; ++trial) {
    const int w = 1 + rng.below(64), h = 1 + rng.below(64);
    std::vector<std::uint8_t> sites(static_cast<std::size_t>(w * h), 0);
    const int count = trial % 10 == 0 ? 1 : 1 + rng.below(w * h / 4 + 1);
    for (int i = 0; i < count; ++i) sites[static_cast<std::size_t>(rng.below(w * h))] = static_cast<std::uint8_t>(1 + rng.below(20));
    std::vector<std::uint16_t> d(sites.size());
    std::vector<std::uint8_t> labels(sites.size());
    ASSERT_TRUE(transform.compute(sites.data(), w, h, d.data(), labels.data()));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        int best = std::numeric_limits<int>::max(), bestWithLabel = std::numeric_limits<int>::max();
        const std::uint8_t label = labels[static_cast<std::size_t>(y * w + x)];
        for (int v = 0; v < h; ++v) {
          for (int u = 0; u < w; ++u) {
            const std::uint8_t s = sites[static_cast<std::size_t>(v * w + u)];
            if (s == 0) continue;
            const int dd = (u - x) * (u - x) + (v - y) * (v - y);
            best = std::min(best, dd);
            if (s == label) bestWithLabel = std::min(bestWithLabel, dd);
          }
        }
        ASSERT_EQ(d[static_cast<std::size_t>(y * w + x)], best) << trial << " " << x << "," << y;
        ASSERT_EQ(bestWithLabel, best) << "label " << int(label) << " is not a nearest site's";
      }
    }
  }
  std::vector<std::uint8_t> empty(16, 0);
  std::vector<std::uint16_t> d(16, 7);
  std::vector<std::uint8_t> l(16, 7);
  EXPECT_FALSE(transform.compute(empty.data(), 4, 4, d.data(), l.data()));
}

// Colour k is printed on patches k and k + 10: each colour's two patches lie apart in
// drawPatchHand's layout.
Garment splitGarment() {
  Garment g = defaultGlove();
  for (int p = 0; p < kPatchCount; ++p) g.patchColour[static_cast<std::size_t>(p)] = static_cast<std::uint8_t>(p % kColourCount + 1);
  return g;
}

TEST(PoseAssistedConfig, ValidationNamesTheField) {
  PoseAssistedConfig c;
  EXPECT_TRUE(validatePoseAssistedConfig(c).isOk());
  c.threshold = -1.0f;
  EXPECT_NE(validatePoseAssistedConfig(c).message().find("threshold"), std::string::npos);
  c = {};
  c.priorGain = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(validatePoseAssistedConfig(c).message().find("priorGain"), std::string::npos);
  c = {};
  c.maxGridSide = 2;
  const Result<PoseAssistedClassifier> r = PoseAssistedClassifier::create(testing::paletteModel(5.0f), defaultGlove(), c);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find("maxGridSide"), std::string::npos);
  Garment bad = defaultGlove();
  bad.patchColour[3] = 11;
  const Result<PoseAssistedClassifier> r2 = PoseAssistedClassifier::create(testing::paletteModel(5.0f), bad, {});
  ASSERT_FALSE(r2.isOk());
  EXPECT_NE(r2.message().find("patch 4"), std::string::npos) << r2.message();
}

struct Rates {
  double correct = 0, incorrect = 0;  // fractions of the glove pixels (Figure 5-7's axes)
};

Rates rates(const Image<std::uint8_t>& truthPatches, const Garment& g, ConstIdImageView colours) {
  Rates r;
  int glove = 0;
  for (int y = 0; y < colours.height; ++y) {
    for (int x = 0; x < colours.width; ++x) {
      const std::uint8_t p = truthPatches.at(x, y);
      const std::uint8_t truth = p == 0 ? kBackground : g.patchColour[p - 1u];
      const std::uint8_t got = colours.at(x, y);
      glove += truth != kBackground;
      if (got == kBackground) continue;
      (got == truth ? r.correct : r.incorrect) += 1.0;
    }
  }
  r.correct /= glove;
  r.incorrect /= glove;
  return r;
}

// Two confusable colours: colour 1 on the left patch is lit so that it falls between its
// Gaussian and colour 2's; colour 2 is predicted only far to the right, and a colour-2
// distractor lies in the far corner of the region. The plain classifier (§5.3.1, T = 3) loses
// most of patch 1 and takes the distractor; the pose prior keeps patch 1 and drops the
// distractor.
TEST(PoseAssistedClassifier, BeatsThePlainClassifierOnConfusableColours) {
  ColourModel model = testing::paletteModel(6.0f);
  model.colours[0].mean = Vec3f(200, 60, 40);
  model.colours[1].mean = Vec3f(200, 100, 40);  // 6.2 sigma from colour 1
  const Garment g = splitGarment();
  const int size = 240;
  Image<std::uint8_t> truth(size, size), predicted(size, size);
  testing::fillRect(truth, 10, 10, 70, 70, 1);      // colour 1
  testing::fillRect(truth, 170, 10, 230, 70, 2);    // colour 2
  testing::fillRect(truth, 90, 100, 150, 160, 3);   // colours 3..5 elsewhere on the hand
  testing::fillRect(truth, 10, 100, 70, 160, 4);
  testing::fillRect(truth, 170, 100, 230, 160, 5);
  // The blended pose is a few pixels off.
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) predicted.at(x, y) = truth.at(std::clamp(x - 3, 0, size - 1), std::clamp(y + 2, 0, size - 1));
  RgbImage frame(size, size);
  testing::renderFrame(truth, g, model, Mat3f::Identity(), 4.0f, {128, 128, 128}, 7, frame);
  std::mt19937 rng(8);
  std::normal_distribution<float> noise(0.0f, 4.0f);
  const Vec3f between = model.colours[0].mean + 0.5f * (model.colours[1].mean - model.colours[0].mean);
  const auto put = [&](int x, int y, const Vec3f& c) {
    for (int ch = 0; ch < 3; ++ch) frame.pixel(x, y)[ch] = static_cast<std::uint8_t>(std::clamp(std::lround(c[ch] + noise(rng)), 0l, 255l));
  };
  for (int y = 10; y < 70; ++y)
    for (int x = 10; x < 70; ++x) put(x, y, between);
  for (int y = 195; y < 235; ++y)
    for (int x = 5; x < 45; ++x) put(x, y, model.colours[1].mean);  // the distractor

  const ImageRegion region = ImageRegion::whole(size, size);
  const float scale = 200.0f;
  Image<std::uint8_t> plainIds(size, size), refined(size, size), patches(size, size);
  Result<PoseAssistedClassifier> pac = PoseAssistedClassifier::create(model, g);
  ASSERT_TRUE(pac.isOk()) << pac.message();
  const PoseAssistedInput input{frame.view(), region, WhiteBalanceQ12{}, std::as_const(predicted).view(), scale, {}};
  const PoseAssistedStats stats = pac->classify(input, {refined.view(), patches.view()});
  EXPECT_EQ(stats.predictedColours, 5);
  EXPECT_EQ(stats.cellSize, 4);
  const Rates refinedRates = rates(truth, g, std::as_const(refined).view());

  ColourClassifier plain(model, size);
  RegionClassifyOptions noDenoise;
  noDenoise.denoise = false;
  Rates plainAt3;
  std::printf("plain Gaussian classifier (T: correct / incorrect):");
  for (const float t : {2.0f, 3.0f, 4.0f, 5.0f, 6.0f}) {
    plain.setThreshold(t);
    plain.classifyRegion(frame.view(), region, WhiteBalanceQ12{}, noDenoise, plainIds.view());
    const Rates r = rates(truth, g, std::as_const(plainIds).view());
    std::printf("  %.0f: %.1f%% / %.1f%%", static_cast<double>(t), 100 * r.correct, 100 * r.incorrect);
    if (t == 3.0f) plainAt3 = r;
    // At no threshold does the plain classifier match the refined one on both axes.
    EXPECT_TRUE(r.correct < refinedRates.correct || r.incorrect > refinedRates.incorrect) << t;
  }
  std::printf("\npose-assisted (T = 5, C = 6/s): %.1f%% / %.1f%%\n", 100 * refinedRates.correct, 100 * refinedRates.incorrect);
  EXPECT_GT(refinedRates.correct, plainAt3.correct + 0.08);  // patch 1 is a fifth of the glove
  EXPECT_GT(refinedRates.correct, 0.98);
  EXPECT_LT(refinedRates.incorrect, 0.5 * plainAt3.incorrect);
  // The distractor, 170 pixels from the nearest predicted colour 2, is background now.
  int distractor = 0;
  for (int y = 195; y < 235; ++y)
    for (int x = 5; x < 45; ++x) distractor += refined.at(x, y) != kBackground;
  EXPECT_LT(distractor, 40);
}

// Image pixels get the patch that rendered them: each colour covers two patches, and the
// nearest predicted pixel of the pixel's colour tells them apart.
TEST(PoseAssistedClassifier, LabelsPixelsWithThePatchThatRenderedThem) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Garment g = splitGarment();
  Image<std::uint8_t> truth(320, 240), predicted(320, 240);
  testing::drawPatchHand(truth, 170, 150, 90);
  testing::drawPatchHand(predicted, 172, 149, 88);  // the blended pose: a little off
  RgbImage frame(320, 240);
  const Vec3f gain(0.9f, 1.0f, 0.8f);
  testing::renderFrame(truth, g, model, Mat3f(gain.asDiagonal()), 3.0f, {90, 90, 90}, 4, frame);
  const ImageRegion region{60, 0, 300, 240};
  Image<std::uint8_t> colours(region.width(), region.height()), patches(region.width(), region.height());
  Result<PoseAssistedClassifier> pac = PoseAssistedClassifier::create(model, g);
  ASSERT_TRUE(pac.isOk());
  const PoseAssistedInput input{frame.view(), region, WhiteBalanceQ12::fromMatrix(gain.cwiseInverse().asDiagonal()),
                                std::as_const(predicted).view(), 180.0f, {}};
  const PoseAssistedStats stats = pac->classify(input, {colours.view(), patches.view()});
  EXPECT_EQ(stats.predictedColours, kColourCount);
  int glove = 0, correctColour = 0, correctPatch = 0;
  for (int y = 0; y < region.height(); ++y) {
    for (int x = 0; x < region.width(); ++x) {
      const std::uint8_t p = truth.at(x + region.x0, y + region.y0);
      const std::uint8_t c = colours.at(x, y);
      EXPECT_EQ(c == kBackground, patches.at(x, y) == 0);
      if (c != kBackground) {
        EXPECT_EQ(g.patchColour[patches.at(x, y) - 1u], c);  // a patch of the pixel's colour
      }
      if (p == 0) continue;
      ++glove;
      if (c != g.patchColour[p - 1u]) continue;
      ++correctColour;
      correctPatch += patches.at(x, y) == p;
    }
  }
  EXPECT_EQ(stats.classified, [&] { int n = 0; for (int y = 0; y < region.height(); ++y) for (int x = 0; x < region.width(); ++x) n += colours.at(x, y) != 0; return n; }());
  EXPECT_GT(correctColour, glove * 97 / 100);
  EXPECT_EQ(correctPatch, correctColour);
}

// A colour the pose does not predict anywhere in the region is never chosen, and the
// foreground mask suppresses its pixels.
TEST(PoseAssistedClassifier, NeverChoosesAnUnpredictedColourAndHonoursTheMask) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Garment g = splitGarment();
  Image<std::uint8_t> truth(100, 100), predicted(100, 100), mask(100, 100, 1);
  testing::fillRect(truth, 10, 10, 40, 40, 1);
  testing::fillRect(truth, 60, 60, 90, 90, 2);
  testing::fillRect(predicted, 10, 10, 40, 40, 1);  // patch 2 is not predicted
  testing::fillRect(mask, 0, 0, 25, 100, 0);
  RgbImage frame(100, 100);
  testing::renderFrame(truth, g, model, Mat3f::Identity(), 2.0f, {128, 128, 128}, 5, frame);
  Image<std::uint8_t> colours(100, 100), patches(100, 100);
  Result<PoseAssistedClassifier> pac = PoseAssistedClassifier::create(model, g);
  ASSERT_TRUE(pac.isOk());
  const PoseAssistedInput input{frame.view(), ImageRegion::whole(100, 100), WhiteBalanceQ12{},
                                std::as_const(predicted).view(), 100.0f, std::as_const(mask).view()};
  const PoseAssistedStats stats = pac->classify(input, {colours.view(), patches.view()});
  EXPECT_EQ(stats.predictedColours, 1);
  int colour1 = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      ASSERT_NE(colours.at(x, y), 2);
      if (x < 25) {
        ASSERT_EQ(colours.at(x, y), kBackground);
      }
      colour1 += colours.at(x, y) == 1;
    }
  }
  EXPECT_EQ(colour1, 15 * 30);  // the unmasked part of patch 1
  EXPECT_EQ(stats.classified, colour1);
}

// A region much larger than the prior's reach T / C: pixels of a perfect colour-1 match are
// classified out to about T s / C from the one predicted patch and no farther. The classifier
// does not look at pixels beyond its bound on that reach; this checks the bound cuts nothing
// the score would have kept (the farthest classified pixel is where T / C puts it).
TEST(PoseAssistedClassifier, ClassifiesOutToThePriorsReachAndNoFarther) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Garment g = splitGarment();
  const int size = 360;
  Image<std::uint8_t> truth(size, size, 1), predicted(size, size);
  testing::fillRect(predicted, 175, 175, 184, 184, 1);  // inclusive: 10 x 10 in the middle
  RgbImage frame(size, size);
  testing::renderFrame(truth, g, model, Mat3f::Identity(), 0.0f, {0, 0, 0}, 1, frame);
  Image<std::uint8_t> colours(size, size), patches(size, size);
  colours.fill(77);
  patches.fill(77);
  Result<PoseAssistedClassifier> pac = PoseAssistedClassifier::create(model, g);
  ASSERT_TRUE(pac.isOk());
  const float s = 60.0f;  // C = 6 / 60: T / C = 50 pixels
  const PoseAssistedInput input{frame.view(), ImageRegion::whole(size, size), WhiteBalanceQ12{},
                                std::as_const(predicted).view(), s, {}};
  const PoseAssistedStats stats = pac->classify(input, {colours.view(), patches.view()});
  ASSERT_EQ(stats.cellSize, 6);
  float farthest = 0.0f;
  int classified = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const std::uint8_t c = colours.at(x, y);
      ASSERT_TRUE(c == kBackground || c == 1) << x << "," << y;
      ASSERT_EQ(patches.at(x, y), c == 1 ? 1 : 0) << x << "," << y;
      if (c != 1) continue;
      ++classified;
      const float dx = static_cast<float>(std::max({175 - x, x - 184, 0}));
      const float dy = static_cast<float>(std::max({175 - y, y - 184, 0}));
      farthest = std::max(farthest, std::sqrt(dx * dx + dy * dy));
    }
  }
  EXPECT_EQ(stats.classified, classified);
  // Distances are whole cells of 6 pixels: the edge lies within about two cells of 50 pixels.
  EXPECT_GT(farthest, 50.0f - 12.0f);
  EXPECT_LT(farthest, 50.0f + 12.0f);
}

}  // namespace
}  // namespace chromocap
