// §4.2 code features: computeCode against a direct evaluation of the stumps, the squared
// threshold convention, the stored stumps, and a golden checksum of codes (checked on x86,
// aarch64 and armhf: integer features, so the codes are bit-identical).
#include "codes_test_support.h"

#include "chromocap/checksum.h"
#include "chromocap/code_features.h"

#include <gtest/gtest.h>

namespace chromocap {
namespace {

bool directBit(const TinyDistanceField& f, const CodeStump& s) {
  const int colour = s.feature / kTinyPixels + 1;
  const int pixel = s.feature % kTinyPixels;
  return f.at(colour, pixel % kTinySize, pixel / kTinySize) > s.threshold;
}

TEST(CodeFeatures, ThresholdIsOnTheSquaredDistance) {
  TinyImage image;
  image.at(10, 10) = 3;
  auto field = std::make_unique<TinyDistanceField>();
  computeDistanceField(image, *field);
  // Pixel (13, 14) of colour 3 is 5 px away: squared 25.
  const auto feature = static_cast<std::uint16_t>((3 - 1) * kTinyPixels + 14 * kTinySize + 13);
  const std::vector<CodeStump> stumps = {{feature, 24}, {feature, 25}, {feature, 0},
                                         // colour 4 is absent: every pixel is at the cap
                                         {static_cast<std::uint16_t>(3 * kTinyPixels), kDistanceCapSquared - 1}};
  std::uint64_t code = ~0ull;
  computeCode(*field, stumps, &code);
  EXPECT_EQ(code, 0b1101u);  // > 24 yes, > 25 no, > 0 yes, cap > 399 yes; unused bits zero
}

TEST(CodeFeatures, MatchesDirectEvaluationOnHandMadeImages) {
  std::vector<TinyImage> images(3);
  for (int x = 0; x < kTinySize; ++x) images[0].at(x, 20) = 1;            // a line
  for (int y = 5; y < 15; ++y)
    for (int x = 5; x < 15; ++x) images[1].at(x, y) = static_cast<std::uint8_t>(1 + (x + y) % 10);
  images[2].at(0, 0) = 10;                                                 // a corner pixel
  images[2].at(39, 39) = 2;
  const auto stumps = testing::fixedStumps(300, 7);  // spans five words, the last partial
  auto field = std::make_unique<TinyDistanceField>();
  for (const TinyImage& image : images) {
    computeDistanceField(image, *field);
    std::array<std::uint64_t, 8> code;
    code.fill(~0ull);
    computeCode(*field, stumps, code.data());
    for (std::size_t n = 0; n < stumps.size(); ++n)
      ASSERT_EQ((code[n / 64] >> (n % 64)) & 1u, directBit(*field, stumps[n]) ? 1u : 0u) << "bit " << n;
    EXPECT_EQ(code[4] >> (300 - 256), 0u) << "bits past the code length must be zero";
    EXPECT_EQ(code[5], ~0ull) << "wrote past codeWords(300)";
  }
}

TEST(CodeFeatures, DatabaseStumpsRoundTrip) {
  const auto bytes = testing::syntheticDatabase(20, 70);
  const auto db = testing::openBytes(bytes);
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  const auto stored = databaseStumps(*db.view);
  const auto expected = testing::fixedStumps(70, 42);
  ASSERT_EQ(stored.size(), expected.size());
  for (std::size_t n = 0; n < stored.size(); ++n) {
    EXPECT_EQ(stored[n].feature, expected[n].feature);
    EXPECT_EQ(stored[n].threshold, expected[n].threshold);
  }
  const auto none = testing::openBytes(testing::syntheticDatabase(5, 0));
  ASSERT_TRUE(none.view.isOk());
  EXPECT_TRUE(databaseStumps(*none.view).empty());
}

TEST(CodeFeatures, GoldenChecksum) {
  std::vector<TinyImage> images;
  for (std::uint32_t i = 0; i < 64; ++i) images.push_back(testing::syntheticEntry(i).tiny);
  const auto rows = testing::codeRows(images, testing::fixedStumps(192, 2024));
  // Produced on x86-64; any architecture must reproduce it bit for bit.
  EXPECT_EQ(fnv1a64(rows), 0x8F40DC4F91EDDFD2ull);
}

}  // namespace
}  // namespace chromocap
