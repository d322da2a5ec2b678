#include "chromocap/colour_model.h"

#include "vision_test_util.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace chromocap {
namespace {

std::vector<std::vector<RgbSample>> noisySamples(float sigma, int perColour, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, sigma);
  std::vector<std::vector<RgbSample>> samples(kColourCount);
  for (int c = 0; c < kColourCount; ++c) {
    for (int i = 0; i < perColour; ++i) {
      RgbSample p{};
      for (int ch = 0; ch < 3; ++ch) {
        const float v = static_cast<float>(testing::kTestPalette[static_cast<std::size_t>(c)][static_cast<std::size_t>(ch)]) + noise(rng);
        p[static_cast<std::size_t>(ch)] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0l, 255l));
      }
      samples[static_cast<std::size_t>(c)].push_back(p);
    }
  }
  return samples;
}

TEST(FitColourModel, RecoversMeansAndCovariancesOfLabelledSamples) {
  const auto samples = noisySamples(6.0f, 4000, 1);
  const Result<ColourModel> model = fitColourModel(samples);
  ASSERT_TRUE(model.isOk()) << model.message();
  for (int c = 0; c < kColourCount; ++c) {
    const ColourGaussian& g = model->colours[static_cast<std::size_t>(c)];
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(g.mean[ch], testing::kTestPalette[static_cast<std::size_t>(c)][static_cast<std::size_t>(ch)], 0.5f);
      // 36 from the noise (+1/12 rounding) plus the LUT quantisation variance.
      EXPECT_NEAR(g.covariance(ch, ch), 36.0f + 1.0f / 12.0f + kColourQuantisationVariance, 3.0f);
    }
    EXPECT_NEAR(g.covariance(0, 1), 0.0f, 2.0f);
  }
}

TEST(FitColourModel, RefusesTooFewSamplesOrTheWrongNumberOfColours) {
  auto samples = noisySamples(6.0f, 50, 2);
  samples[3].resize(kMinColourSamples - 1);
  const Result<ColourModel> few = fitColourModel(samples);
  ASSERT_FALSE(few.isOk());
  EXPECT_NE(few.message().find("colour 4"), std::string::npos) << few.message();
  samples.pop_back();
  EXPECT_FALSE(fitColourModel(samples).isOk());
}

TEST(ColourModelText, RoundTripsExactly) {
  const Result<ColourModel> model = fitColourModel(noisySamples(7.3f, 500, 3));
  ASSERT_TRUE(model.isOk());
  const std::string text = formatColourModel(*model);
  const Result<ColourModel> back = parseColourModel(text, "model.txt");
  ASSERT_TRUE(back.isOk()) << back.message();
  for (int c = 0; c < kColourCount; ++c) {
    EXPECT_EQ(back->colours[static_cast<std::size_t>(c)].mean, model->colours[static_cast<std::size_t>(c)].mean);
    EXPECT_EQ(back->colours[static_cast<std::size_t>(c)].covariance, model->colours[static_cast<std::size_t>(c)].covariance);
  }
  EXPECT_EQ(formatColourModel(*back), text);
}

TEST(ColourModelText, AcceptsCommentsAndAnyLineOrder) {
  std::string text = "# my glove\nchromocap-colour-model 1\n\n";
  for (int c = kColourCount; c >= 1; --c) {
    text += "colour " + std::to_string(c) + " mean 1 2 3 covariance 4 0 0 4 0 4  # c\n";
  }
  const Result<ColourModel> model = parseColourModel(text, "m");
  ASSERT_TRUE(model.isOk()) << model.message();
  EXPECT_EQ(model->colours[9].mean, Vec3f(1, 2, 3));
  EXPECT_EQ(model->colours[9].covariance, Mat3f::Identity() * 4.0f);
}

// Builds a valid file with line `line` (1-based, header is line 1) replaced.
std::string withLine(int line, const std::string& replacement) {
  std::string text;
  for (int l = 1; l <= kColourCount + 1; ++l) {
    if (l == line) {
      text += replacement + "\n";
    } else if (l == 1) {
      text += "chromocap-colour-model 1\n";
    } else {
      text += "colour " + std::to_string(l - 1) + " mean 10 20 30 covariance 9 1 0 9 0 9\n";
    }
  }
  return text;
}

void expectError(const std::string& text, const std::string& needle1, const std::string& needle2) {
  const Result<ColourModel> r = parseColourModel(text, "glove.colours");
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find(needle1), std::string::npos) << r.message();
  EXPECT_NE(r.message().find(needle2), std::string::npos) << r.message();
}

TEST(ColourModelText, ErrorsNameTheSourceLineAndField) {
  ASSERT_TRUE(parseColourModel(withLine(0, ""), "ok").isOk());
  expectError(withLine(1, "chromocap-colour-model 7"), "glove.colours:1:", "unsupported version 7");
  expectError(withLine(1, "some other file"), "glove.colours:1:", "header");
  expectError(withLine(4, "colour 3 mean 10 x 30 covariance 9 0 0 9 0 9"), "glove.colours:4:", "'mean'");
  expectError(withLine(4, "colour 3 mean 10 20 covariance 9 0 0 9 0 9"), "glove.colours:4:", "'mean'");
  expectError(withLine(5, "colour 4 mean 1 2 3 covariance 9 0 0 9 0"), ":5:", "'covariance'");
  expectError(withLine(5, "colour 4 mean 1 2 3 covariance 1 5 0 1 0 1"), ":5:", "positive definite");
  expectError(withLine(6, "colour 11 mean 1 2 3 covariance 1 0 0 1 0 1"), ":6:", "'colour'");
  expectError(withLine(6, "colour 4 mean 1 2 3 covariance 1 0 0 1 0 1"), ":6:", "appears twice");
  expectError(withLine(7, "color 6 mean 1 2 3 covariance 1 0 0 1 0 1"), ":7:", "unknown keyword");
  expectError(withLine(11, "# colour 10 deleted"), "glove.colours", "id 10 is missing");
  expectError("", "glove.colours", "empty");
}

}  // namespace
}  // namespace chromocap
