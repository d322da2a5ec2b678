// The run-length tiny record of database format 2 (core/src/database/tiny_runs.h): every map
// survives the round trip exactly, the encoding is the compact canonical one, and malformed
// bytes are named by the validator and decoded safely.
#include "database_test_support.h"

#include "database/tiny_runs.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace chromocap {
namespace {

std::vector<std::byte> encode(const TinyImage& t) {
  std::vector<std::byte> out;
  detail::appendTinyRuns(t, out);
  return out;
}

void expectRoundTrip(const TinyImage& t, const std::string& what) {
  const std::vector<std::byte> record = encode(t);
  EXPECT_EQ(detail::tinyRunsProblem(record), "") << what;
  EXPECT_GE(record.size(), dbformat::tiny::kMinRecordSize) << what;
  EXPECT_LE(record.size(), dbformat::tiny::kMaxRecordSize) << what;
  TinyImage back;
  back.ids.fill(7);  // the decoder must overwrite everything
  detail::decodeTinyRuns(record, back);
  EXPECT_EQ(back, t) << what;
}

TEST(TinyRuns, EdgeCasesRoundTrip) {
  TinyImage empty;
  expectRoundTrip(empty, "empty");
  EXPECT_EQ(encode(empty).size(), 40u);  // one byte per empty row

  TinyImage full;
  full.ids.fill(10);  // rows of 40: runs of 16 + 16 + 8
  expectRoundTrip(full, "one colour everywhere");
  EXPECT_EQ(encode(full).size(), 40u * (2 + 3));

  TinyImage checker;  // the worst case: every pixel its own run
  for (int y = 0; y < kTinySize; ++y)
    for (int x = 0; x < kTinySize; ++x) checker.at(x, y) = static_cast<std::uint8_t>(1 + (x + y) % 2);
  expectRoundTrip(checker, "checkerboard");
  EXPECT_EQ(encode(checker).size(), dbformat::tiny::kMaxRecordSize);

  TinyImage corners;  // glove at both ends of a row, background between, first and last rows
  corners.at(0, 0) = 1;
  corners.at(39, 0) = 2;
  corners.at(39, 39) = 3;
  expectRoundTrip(corners, "corners");
  // row 0: x0, n, run(1), bg runs 16 + 16 + 6, run(2); rows 1..38 empty; row 39: 39, 1, run(3)
  EXPECT_EQ(encode(corners).size(), 2u + 5u + 38u + 3u);
}

TEST(TinyRuns, SyntheticAndNoisyImagesRoundTrip) {
  for (std::uint32_t i = 0; i < 200; ++i) {
    TinyImage t = testing::syntheticEntry(i).tiny;
    std::mt19937 rng(5 + i);
    for (std::uint32_t k = 0; k < i % 50; ++k)
      t.ids[rng() % kTinyPixels] = static_cast<std::uint8_t>(rng() % (kColourCount + 1));
    expectRoundTrip(t, "image " + std::to_string(i));
  }
}

TEST(TinyRuns, TheValidatorNamesTheRowAndTheProblem) {
  TinyImage t;
  t.at(3, 2) = 4;
  t.at(4, 2) = 4;
  const std::vector<std::byte> good = encode(t);  // FF FF | 03 02 41 | FF x 37
  ASSERT_EQ(good.size(), 2u + 3u + 37u);
  auto problem = [&](std::size_t at, std::byte value) {
    std::vector<std::byte> bad = good;
    bad[at] = value;
    return detail::tinyRunsProblem(bad);
  };
  EXPECT_EQ(problem(2, std::byte{40}), "row 2: first column 40 is outside 0..39");
  EXPECT_EQ(problem(3, std::byte{0}), "row 2: span 0 from column 3 leaves the image");
  EXPECT_EQ(problem(3, std::byte{38}), "row 2: span 38 from column 3 leaves the image");
  EXPECT_EQ(problem(4, std::byte{0xB1}), "row 2: invalid colour id 11 at column 3");
  EXPECT_EQ(problem(4, std::byte{0x42}), "row 2: a run at column 3 overruns the span");
  // A run one short: the next row's 0xFF is then read as a run of id 15.
  EXPECT_EQ(problem(4, std::byte{0x40}), "row 2: invalid colour id 15 at column 4");
  EXPECT_EQ(detail::tinyRunsProblem(std::span<const std::byte>(good).first(good.size() - 1)),
            "row 39: the record ends before it");
  std::vector<std::byte> longer = good;
  longer.push_back(std::byte{0xFF});
  EXPECT_EQ(detail::tinyRunsProblem(longer), "1 bytes after row 39");
}

TEST(TinyRuns, MalformedBytesDecodeTheirValidPrefixWithoutReadingFurther) {
  const std::vector<std::byte> good = encode(testing::syntheticEntry(4).tiny);
  for (std::size_t cut = 0; cut <= good.size(); ++cut) {
    // A copy of exactly `cut` bytes: AddressSanitizer would flag a read past it.
    const std::vector<std::byte> prefix(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut));
    TinyImage decoded;
    detail::decodeTinyRuns(prefix, decoded);
    for (std::uint8_t id : decoded.ids) ASSERT_LE(id, kColourCount);
  }
  std::vector<std::byte> garbage(300);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    for (std::byte& b : garbage) b = static_cast<std::byte>(rng());
    TinyImage decoded;
    detail::decodeTinyRuns(garbage, decoded);
    for (std::uint8_t id : decoded.ids) ASSERT_LE(id, kColourCount);
  }
}

}  // namespace
}  // namespace chromocap
