#include "chromocap/colour_classifier.h"

#include "vision_test_util.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cstdio>
#include <random>
#include <vector>

namespace chromocap {
namespace {

using testing::kTestPalette;

RgbSample noisy(int colour, const Vec3f& gain, float sigma, std::mt19937& rng) {
  std::normal_distribution<float> noise(0.0f, sigma);
  RgbSample p{};
  for (int ch = 0; ch < 3; ++ch) {
    const float v = gain[ch] * static_cast<float>(kTestPalette[static_cast<std::size_t>(colour)][static_cast<std::size_t>(ch)]) + noise(rng);
    p[static_cast<std::size_t>(ch)] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0l, 255l));
  }
  return p;
}

ColourModel fittedModel(float sigma) {
  std::mt19937 rng(11);
  std::vector<std::vector<RgbSample>> samples(kColourCount);
  for (int c = 0; c < kColourCount; ++c) {
    for (int i = 0; i < 3000; ++i) samples[static_cast<std::size_t>(c)].push_back(noisy(c, Vec3f::Ones(), sigma, rng));
  }
  Result<ColourModel> model = fitColourModel(samples);
  EXPECT_TRUE(model.isOk()) << model.message();
  return *model;
}

// The rule of §5.3.1 evaluated directly, in double: the reference the table must match.
std::uint8_t exactRule(const ColourModel& m, const Mat3f& w, float t, const Vec3f& rgb) {
  const Vec3d v = (w.cast<double>() * rgb.cast<double>());
  double best = static_cast<double>(t) * t;
  std::uint8_t id = kBackground;
  for (int k = 0; k < kColourCount; ++k) {
    const ColourGaussian& g = m.colours[static_cast<std::size_t>(k)];
    const Vec3d d = v - g.mean.cast<double>();
    const double q = d.dot(g.covariance.cast<double>().inverse() * d);
    if (q < best) {
      best = q;
      id = static_cast<std::uint8_t>(k + 1);
    }
  }
  return id;
}

struct Outcome {
  double correct = 0, background = 0, confused = 0;  // fractions of all pixels
};

// How noisy pixels of every colour, seen under `gain`, are classified.
Outcome classifyPatches(const ColourClassifier& classifier, const Vec3f& gain, float sigma) {
  std::mt19937 rng(5);
  const int perColour = 64 * 64;
  RgbImage image(64, 64 * kColourCount);
  for (int c = 0; c < kColourCount; ++c) {
    for (int i = 0; i < perColour; ++i) {
      const RgbSample p = noisy(c, gain, sigma, rng);
      std::copy(p.begin(), p.end(), image.pixel(i % 64, c * 64 + i / 64));
    }
  }
  Image<std::uint8_t> ids(image.width(), image.height());
  classifier.classify(image.view(), ids.view());
  Outcome o;
  const double n = perColour * kColourCount;
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      const std::uint8_t id = ids.at(x, y);
      (id == y / 64 + 1 ? o.correct : id == kBackground ? o.background : o.confused) += 1.0 / n;
    }
  }
  return o;
}

double accuracy(const ColourClassifier& classifier, const Vec3f& gain, float sigma) {
  return classifyPatches(classifier, gain, sigma).correct;
}

// A 3-D Gaussian sample lies beyond Mahalanobis distance 3 with probability
// P(chi2_3 > 9) = 2.9%: at the thesis' T = 3 that fraction of true glove pixels is rejected as
// background by design (T = 3 means 3 sigma per axis, not 99.7% coverage in 3-D). The fitted
// covariance includes the LUT quantisation, so the table rejects the same fraction.
TEST(ColourClassifier, AtTEquals3RejectsTheGaussianTailAndNeverConfusesColours) {
  const ColourClassifier classifier(fittedModel(5.0f));
  const Outcome o = classifyPatches(classifier, Vec3f::Ones(), 5.0f);
  EXPECT_NEAR(o.background, 0.029, 0.006);
  EXPECT_LT(o.confused, 0.0005);
}

TEST(ColourClassifier, ClassifiesNoisyGloveColoursAbove98Percent) {
  ColourClassifier classifier(fittedModel(5.0f));
  classifier.setThreshold(3.5f);  // P(chi2_3 > 12.25) = 0.66%
  EXPECT_GT(accuracy(classifier, Vec3f::Ones(), 5.0f), 0.98);
}

TEST(ColourClassifier, LabelsGreyBrownWhiteAndBlackAsBackground) {
  const ColourClassifier classifier(fittedModel(5.0f));
  for (const auto& rgb : std::vector<std::array<int, 3>>{
           {128, 128, 128}, {60, 60, 60}, {120, 80, 50}, {150, 110, 70}, {250, 250, 250}, {5, 5, 5}}) {
    EXPECT_EQ(classifier.classifyPixel(static_cast<std::uint8_t>(rgb[0]), static_cast<std::uint8_t>(rgb[1]),
                                       static_cast<std::uint8_t>(rgb[2])),
              kBackground)
        << rgb[0] << "," << rgb[1] << "," << rgb[2];
  }
}

TEST(ColourClassifier, WhiteBalanceUndoesAColouredIlluminant) {
  ColourClassifier classifier(fittedModel(5.0f));
  // A warm light: the camera sees green at 85% and blue at 70%. Sensor noise (sigma 3) comes
  // after the light, so W = inverse gains amplifies it to at most 4.3, still below the
  // model's 5.5: the corrected accuracy matches the unlit one.
  const Vec3f gain(1.0f, 0.85f, 0.7f);
  const double uncorrected = accuracy(classifier, gain, 3.0f);
  classifier.setWhiteBalance(gain.cwiseInverse().asDiagonal());
  const double corrected = accuracy(classifier, gain, 3.0f);
  EXPECT_LT(uncorrected, 0.5);
  EXPECT_GT(corrected, 0.97);
  EXPECT_EQ(classifier.whiteBalance(), Mat3f(gain.cwiseInverse().asDiagonal()));
}

// The table depends only on the model and T (W is applied per pixel before it).
TEST(ColourClassifier, TableEqualsTheExactRuleAtBinRepresentatives) {
  const ColourModel model = fittedModel(9.0f);
  ColourClassifier classifier(model);
  const Mat3f w = Mat3f::Identity();
  classifier.setThreshold(3.5f);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> bin(0, (1 << kColourLutBits) - 1);
  int glove = 0;
  for (int i = 0; i < 20000; ++i) {
    const int r = bin(rng) * kColourLutBinWidth + kColourLutBinWidth / 2;
    const int g = bin(rng) * kColourLutBinWidth + kColourLutBinWidth / 2;
    const int b = bin(rng) * kColourLutBinWidth + kColourLutBinWidth / 2;
    const std::uint8_t expected = exactRule(model, w, 3.5f, Vec3f(r, g, b));
    ASSERT_EQ(classifier.classifyPixel(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                                       static_cast<std::uint8_t>(b)),
              expected)
        << r << "," << g << "," << b;
    glove += expected != kBackground;
  }
  EXPECT_GT(glove, 50);  // the sample reached the colours, not only background
  // Every pixel value of a bin shares its representative's label.
  for (int v = 0; v < 256; ++v) {
    const int rep = v / kColourLutBinWidth * kColourLutBinWidth + kColourLutBinWidth / 2;
    EXPECT_EQ(classifier.classifyPixel(200, static_cast<std::uint8_t>(v), 30),
              classifier.classifyPixel(200, static_cast<std::uint8_t>(rep), 30));
  }
}

// W is applied to each pixel in Q12 before the table. The former classifier baked W into the
// table, evaluating the exact rule at W times the representative of the pixel's bin; now the
// table is read at the bin of W I. Both agree with the exact rule on the pixel itself except
// near decision boundaries; the per-pixel W agrees at least as often, and with the former
// table on almost every glove pixel.
TEST(ColourClassifier, WhiteBalanceIsAppliedPerPixelBeforeTheTable) {
  const ColourModel model = fittedModel(5.0f);
  ColourClassifier classifier(model);
  Mat3f w;
  w << 1.1f, 0.05f, 0.0f, -0.03f, 0.95f, 0.02f, 0.0f, 0.04f, 1.2f;
  classifier.setWhiteBalance(w);
  const Mat3f cast = w.inverse();
  std::mt19937 rng(9);
  std::normal_distribution<float> noise(0.0f, 5.0f);
  const auto rep = [](int v) { return static_cast<float>(v / kColourLutBinWidth * kColourLutBinWidth + kColourLutBinWidth / 2); };
  int newExact = 0, oldExact = 0, newOld = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto& c = kTestPalette[static_cast<std::size_t>(i % kColourCount)];
    const Vec3f seen = cast * Vec3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
    std::uint8_t p[3];
    for (int ch = 0; ch < 3; ++ch) p[ch] = static_cast<std::uint8_t>(std::clamp(std::lround(seen[ch] + noise(rng)), 0l, 255l));
    const Vec3f pixel(p[0], p[1], p[2]);
    const std::uint8_t exact = exactRule(model, w, kDefaultColourThreshold, pixel);
    const std::uint8_t former = exactRule(model, w, kDefaultColourThreshold, Vec3f(rep(p[0]), rep(p[1]), rep(p[2])));
    const std::uint8_t now = classifier.classifyPixel(p[0], p[1], p[2]);
    // The Q12 product is within half a level (rounding) plus 3 x 255 / 8192 (the Q12
    // coefficients) of the float product, then saturated.
    std::uint8_t balanced[3];
    classifier.whiteBalanceQ12().apply(p, balanced);
    const Vec3f exactBalanced = w * pixel;
    for (int ch = 0; ch < 3; ++ch) ASSERT_LE(std::abs(balanced[ch] - std::clamp(exactBalanced[ch], 0.0f, 255.0f)), 0.6f);
    ASSERT_EQ(now, classifier.lookup(balanced));
    newExact += now == exact;
    oldExact += former == exact;
    newOld += now == former;
  }
  EXPECT_GT(newExact, n * 95 / 100);
  EXPECT_GE(newExact, oldExact);
  EXPECT_GT(newOld, n * 93 / 100);
  std::printf("agreement with the exact rule: per-pixel W %.2f%%, W-baked table %.2f%%; with each other %.2f%%\n",
              100.0 * newExact / n, 100.0 * oldExact / n, 100.0 * newOld / n);
}

TEST(ColourClassifier, AgreesWithTheExactRuleOnAlmostAllPixelsNearTheGloveColours) {
  const ColourModel model = fittedModel(5.0f);
  const ColourClassifier classifier(model);
  std::mt19937 rng(8);
  int agree = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const RgbSample p = noisy(i % kColourCount, Vec3f::Ones(), 5.0f, rng);
    agree += classifier.classifyPixel(p[0], p[1], p[2]) ==
             exactRule(model, Mat3f::Identity(), kDefaultColourThreshold, Vec3f(p[0], p[1], p[2]));
  }
  EXPECT_GT(agree, n * 95 / 100);  // the rest lie in bins a decision boundary crosses
}

TEST(ColourClassifier, ThresholdControlsTolerance) {
  ColourClassifier classifier(fittedModel(5.0f));
  const std::array<int, 3>& red = kTestPalette[0];
  const auto r = static_cast<std::uint8_t>(red[0] + 20), g = static_cast<std::uint8_t>(red[1]),
             b = static_cast<std::uint8_t>(red[2]);  // about 3.7 sigma off in red
  EXPECT_EQ(classifier.classifyPixel(r, g, b), kBackground);
  classifier.setThreshold(5.0f);
  EXPECT_EQ(classifier.classifyPixel(r, g, b), 1);
  EXPECT_FLOAT_EQ(classifier.threshold(), 5.0f);
}

Image<std::uint8_t> idsFrom(const std::vector<std::string>& rows) {
  Image<std::uint8_t> img(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) img.at(x, y) = static_cast<std::uint8_t>(rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] - '0');
  }
  return img;
}

TEST(DenoiseIds, RemovesSpeckleAndFillsHolesButKeepsTwoPixelBars) {
  const Image<std::uint8_t> in = idsFrom({
      "00000000000",
      "03000000000",
      "00000110000",
      "00000110000",
      "00000110000",
      "02222110000",
      "02202110000",
      "02222110000",
      "00000000000",
  });
  Image<std::uint8_t> out(in.width(), in.height());
  denoiseIds(in.view(), out.view());
  EXPECT_EQ(out.at(1, 1), kBackground);  // isolated speckle
  EXPECT_EQ(out.at(3, 6), 2);            // one-pixel hole
  for (int y = 2; y <= 7; ++y) {         // the two-pixel bar
    EXPECT_EQ(out.at(5, y), 1) << y;
    EXPECT_EQ(out.at(6, y), 1) << y;
  }
  EXPECT_EQ(out.at(9, 4), kBackground);
}

TEST(DenoiseIds, RemovesPairsAndLinesButKeepsCorners) {
  const Image<std::uint8_t> in = idsFrom({
      "0000000000",
      "0440000000",
      "0000000000",
      "0000033333",
      "0000033333",
      "0000033333",
      "5555555555",
      "0000000000",
  });
  Image<std::uint8_t> out(in.width(), in.height());
  denoiseIds(in.view(), out.view());
  EXPECT_EQ(out.at(1, 1), kBackground);  // a pair of speckles
  EXPECT_EQ(out.at(2, 1), kBackground);
  EXPECT_EQ(out.at(5, 3), 3);            // the patch's convex corner
  EXPECT_EQ(out.at(9, 3), 3);            // its corner at the image border
  EXPECT_EQ(out.at(2, 6), kBackground);  // a one-pixel line
  int unchanged = 0;
  for (int y = 3; y < 6; ++y) {
    for (int x = 5; x < 10; ++x) unchanged += out.at(x, y) == 3;
  }
  EXPECT_EQ(unchanged, 15);
}

}  // namespace
}  // namespace chromocap

namespace chromocap {
namespace {

TEST(ColourClassifier, ClassifyReadsPaddedRowsAndMatchesClassifyPixel) {
  const ColourClassifier classifier(fittedModel(5.0f));
  const int w = 37, h = 11, rgbStride = 3 * w + 5, idStride = w + 3;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(rgbStride * h));
  std::mt19937 rng(3);
  for (auto& v : rgb) v = static_cast<std::uint8_t>(rng());
  for (int i = 0; i < w * h; i += 3) {  // some glove colours among the random pixels
    const auto& c = testing::kTestPalette[static_cast<std::size_t>(i % kColourCount)];
    for (int ch = 0; ch < 3; ++ch) rgb[static_cast<std::size_t>((i / w) * rgbStride + 3 * (i % w) + ch)] = static_cast<std::uint8_t>(c[static_cast<std::size_t>(ch)]);
  }
  std::vector<std::uint8_t> ids(static_cast<std::size_t>(idStride * h), 0xEE);
  classifier.classify(RgbImageView{rgb.data(), w, h, rgbStride}, IdImageView{ids.data(), w, h, idStride});
  int glove = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = rgb.data() + y * rgbStride + 3 * x;
      ASSERT_EQ(ids[static_cast<std::size_t>(y * idStride + x)], classifier.classifyPixel(p[0], p[1], p[2]));
      glove += ids[static_cast<std::size_t>(y * idStride + x)] != kBackground;
    }
    for (int x = w; x < idStride; ++x) EXPECT_EQ(ids[static_cast<std::size_t>(y * idStride + x)], 0xEE);  // padding untouched
  }
  EXPECT_GE(glove, w * h / 3 - 1);
}

}  // namespace
}  // namespace chromocap
