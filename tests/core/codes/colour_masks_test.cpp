// The re-rank's representation (core/src/codes/colour_masks.h) against the reference distance:
// every shortcut must give tinyDivergence() bit for bit.
#include "codes_test_support.h"

#include "chromocap/tiny_distance.h"
#include "codes/colour_masks.h"
#include "database/tiny_runs.h"

#include <gtest/gtest.h>

namespace chromocap {
namespace {

// Synthetic images plus sparse noise, so that colours are present but far apart too.
TinyImage image(std::uint32_t i) {
  TinyImage t = testing::syntheticEntry(i).tiny;
  std::uint64_t state = 77 + i;
  const int noise = static_cast<int>(i % 4) * 15;
  for (int k = 0; k < noise; ++k)
    t.ids[testing::splitMix(state) % kTinyPixels] =
        static_cast<std::uint8_t>(testing::splitMix(state) % (kColourCount + 1));
  return t;
}

TEST(ColourMasks, NearestPixelEqualsTheDistanceField) {
  auto field = std::make_unique<TinyDistanceField>();
  codes::ColourMasks masks;
  for (std::uint32_t i = 0; i < 6; ++i) {
    const TinyImage t = image(i);
    computeDistanceField(t, *field);
    codes::buildColourMasks(t, masks);
    for (int z = 1; z <= kColourCount; ++z) {
      if (!(masks.present & (1u << (z - 1)))) continue;
      for (int y = 0; y < kTinySize; ++y)
        for (int x = 0; x < kTinySize; ++x)
          ASSERT_EQ(codes::cappedSquaredDistance(masks.rows[static_cast<std::size_t>(z - 1)], x, y),
                    field->at(z, x, y)) << "image " << i << " colour " << z << " (" << x << ", " << y << ")";
    }
  }
}

TEST(ColourMasks, DivergencesEqualTinyDivergence) {
  auto fb = std::make_unique<TinyDistanceField>();
  auto table = std::make_unique<codes::DivergenceTable>();
  codes::ColourMasks ma, mb;
  codes::ColourPixels pa;
  int abandoned = 0;
  for (std::uint32_t i = 0; i < 40; ++i) {
    TinyImage a = image(i), b = image(i % 3 == 0 ? i : i + 1);
    if (i == 5) a = TinyImage{};  // empty image: divergence 0 from it
    computeDistanceField(b, *fb);
    codes::buildColourMasks(a, ma);
    codes::buildColourMasks(b, mb);
    codes::groupPixels(a, pa);
    const std::uint32_t expected = tinyDivergence(a, *fb);
    EXPECT_EQ(codes::divergenceToMasks(pa, mb), expected) << i;
    EXPECT_EQ(codes::divergenceBetweenMasks(ma, mb), expected) << i;
    // With a limit: exact at or below it, something above it otherwise.
    for (std::uint32_t limit : {0u, expected / 2, expected, expected + 1}) {
      const std::uint32_t d = codes::divergenceBetweenMasks(ma, mb, limit);
      if (expected <= limit) EXPECT_EQ(d, expected) << i << " limit " << limit;
      else EXPECT_GT(d, limit) << i << " limit " << limit;
      abandoned += expected > limit;
    }
    // From the run-length record, as the database stores it.
    std::vector<std::byte> record;
    detail::appendTinyRuns(a, record);
    codes::buildDivergenceTable(*fb, *table);
    EXPECT_EQ(codes::divergenceFromRuns(record, *table), expected) << i;
    codes::ColourMasks fromRecord;
    codes::buildColourMasks(record, fromRecord);
    EXPECT_EQ(fromRecord.rows, ma.rows) << i;
    EXPECT_EQ(fromRecord.present, ma.present) << i;
    EXPECT_EQ(fromRecord.pixels, ma.pixels) << i;
  }
  EXPECT_GT(abandoned, 0);
}

// Sparse random images put pixels at every distance from 0 to beyond the cap, so each ring of
// the divergence's pass 2 and the row scan after it are exercised, with and without limits.
TEST(ColourMasks, RandomSparseImagesMatchAtEveryDistance) {
  auto fb = std::make_unique<TinyDistanceField>();
  codes::ColourMasks ma, mb;
  std::uint64_t state = 2024;
  for (int trial = 0; trial < 300; ++trial) {
    TinyImage a, b;
    const int colours = 1 + trial % 4;  // few colours: same-coloured pixels are near and far
    const int density = 1 + trial % 60;
    for (int k = 0; k < density * 8; ++k) {
      a.ids[testing::splitMix(state) % kTinyPixels] = static_cast<std::uint8_t>(1 + testing::splitMix(state) % colours);
      b.ids[testing::splitMix(state) % kTinyPixels] = static_cast<std::uint8_t>(1 + testing::splitMix(state) % colours);
    }
    computeDistanceField(b, *fb);
    codes::buildColourMasks(a, ma);
    codes::buildColourMasks(b, mb);
    const std::uint32_t expected = tinyDivergence(a, *fb);
    ASSERT_EQ(codes::divergenceBetweenMasks(ma, mb), expected) << trial;
    for (std::uint32_t limit : {expected / 3, expected - expected / 10, expected}) {
      const std::uint32_t d = codes::divergenceBetweenMasks(ma, mb, limit);
      if (expected <= limit) ASSERT_EQ(d, expected) << trial;
      else ASSERT_GT(d, limit) << trial;
    }
  }
}

// A record read without full verification may be corrupt: the re-rank must see exactly what
// DatabaseView::tinyImage decodes (the valid prefix), never read past the record.
TEST(ColourMasks, MalformedRecordsAgreeWithTheirDecodedImage) {
  const TinyImage b = image(2);
  auto fb = std::make_unique<TinyDistanceField>();
  computeDistanceField(b, *fb);
  auto table = std::make_unique<codes::DivergenceTable>();
  codes::buildDivergenceTable(*fb, *table);
  std::vector<std::byte> good;
  detail::appendTinyRuns(image(3), good);
  for (std::size_t at = 0; at < good.size(); at += 3)
    for (std::byte damage : {std::byte{0xFF}, std::byte{0xB3}, std::byte{0x27}, std::byte{0x00}}) {
      std::vector<std::byte> bad = good;
      bad[at] = damage;
      const std::span<const std::byte> truncated(bad.data(), at + 1);
      for (std::span<const std::byte> record : {std::span<const std::byte>(bad), truncated}) {
        TinyImage decoded;
        detail::decodeTinyRuns(record, decoded);
        codes::ColourMasks masks, expectedMasks;
        codes::buildColourMasks(record, masks);
        codes::buildColourMasks(decoded, expectedMasks);
        ASSERT_EQ(codes::divergenceFromRuns(record, *table), tinyDivergence(decoded, *fb)) << at;
        ASSERT_EQ(masks.rows, expectedMasks.rows) << at;
        ASSERT_EQ(masks.pixels, expectedMasks.pixels) << at;
      }
    }
}

}  // namespace
}  // namespace chromocap
