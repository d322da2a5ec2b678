// What the builder writes is what the tracker reads back: every field within its fixed-point
// step, the tiny image exactly, and the bytes are the same on every run.
#include "database_test_support.h"

#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

namespace chromocap {
namespace {

using testing::openBytes;
using testing::serialised;
using testing::syntheticEntry;
using testing::syntheticWriter;

TEST(Crc32c, MatchesTheStandardCheckValueAndChains) {
  const char text[] = "123456789";
  const auto bytes = std::as_bytes(std::span<const char>(text, 9));
  EXPECT_EQ(crc32c(bytes), 0xE3069283u);
  EXPECT_EQ(crc32c(bytes.subspan(4), crc32c(bytes.first(4))), 0xE3069283u);
  EXPECT_EQ(crc32c({}), 0u);
}

TEST(DatabaseRoundTrip, EveryFieldComesBackWithinItsQuantisation) {
  constexpr std::uint32_t kEntries = 37;
  const auto bytes = serialised(syntheticWriter(kEntries));
  const auto db = openBytes(bytes);
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  const DatabaseView& view = *db.view;
  ASSERT_EQ(view.size(), kEntries);
  EXPECT_FALSE(view.hasCodes());

  for (std::uint32_t i = 0; i < kEntries; ++i) {
    SCOPED_TRACE(i);
    const DatabaseEntry want = syntheticEntry(i);
    const HandPose got = view.pose(i);
    EXPECT_EQ(got.head<3>(), Vec3f::Zero());
    for (int k = dof::kFirstFinger; k < kDofCount; ++k) EXPECT_NEAR(got[k], want.pose[k], 0.5e-4f + 1e-6f);
    // Q14 quaternion: each component within 2^-15, so the rotation within ~1e-4 rad.
    EXPECT_LT(poseRotation(got).angularDistance(poseRotation(want.pose)), 2e-4f);

    const EntryGeometry g = view.geometry(i);
    EXPECT_NEAR(g.wristTiny.x(), want.geometry.wristTiny.x(), 1.f / 128 + 1e-5f);
    EXPECT_NEAR(g.wristTiny.y(), want.geometry.wristTiny.y(), 1.f / 128 + 1e-5f);
    EXPECT_NEAR(g.cropHalfSize, want.geometry.cropHalfSize, 1.f / 32 + 1e-5f);
    EXPECT_NEAR(g.wristDepthOffsetMm, want.geometry.wristDepthOffsetMm, 1.f / 32 + 1e-5f);

    TinyImage tiny;
    view.tinyImage(i, tiny);
    EXPECT_EQ(tiny, want.tiny);

    const PatchCentroids c = view.centroids(i);
    for (std::size_t p = 0; p < kPatchCount; ++p) {
      const std::uint16_t n = want.centroids.pixelCount[p];
      EXPECT_EQ(c.pixelCount[p], n < 255 ? n : 255);
      if (n == 0) continue;
      EXPECT_NEAR(c.position[p].x(), want.centroids.position[p].x(), 1.f / 8 + 1e-5f);
      EXPECT_NEAR(c.position[p].y(), want.centroids.position[p].y(), 1.f / 8 + 1e-5f);
    }
  }
}

TEST(DatabaseRoundTrip, MetadataComesBackExactly) {
  const auto bytes = serialised(syntheticWriter(3));
  const auto db = openBytes(bytes);
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  const DatabaseMetadata want = testing::testMetadata();
  const DatabaseMetadata& got = db.view->metadata();
  EXPECT_EQ(got.handLengthMm, want.handLengthMm);
  EXPECT_EQ(got.garmentName, want.garmentName);
  EXPECT_EQ(got.garmentTableHash, want.garmentTableHash);
  EXPECT_EQ(got.renderCamera.width, want.renderCamera.width);
  EXPECT_EQ(got.renderCamera.height, want.renderCamera.height);
  EXPECT_EQ(got.renderCamera.fx, want.renderCamera.fx);
  EXPECT_EQ(got.renderCamera.fy, want.renderCamera.fy);
  EXPECT_EQ(got.renderCamera.cx, want.renderCamera.cx);
  EXPECT_EQ(got.renderCamera.cy, want.renderCamera.cy);
  EXPECT_EQ(got.renderCamera.distortion, want.renderCamera.distortion);
  EXPECT_EQ(got.referenceDepthMm, want.referenceDepthMm);
  EXPECT_EQ(got.tinySize, 40u);
  EXPECT_EQ(got.builderVersion, want.builderVersion);
  EXPECT_EQ(got.builderSeed, want.builderSeed);
  EXPECT_EQ(got.description, want.description);
  EXPECT_EQ(db.view->sourceName(), "db.chromodb");
}

TEST(DatabaseRoundTrip, GarmentHashTellsTablesApart) {
  std::array<std::uint8_t, kPatchCount> a{}, b{};
  for (std::size_t p = 0; p < kPatchCount; ++p) a[p] = b[p] = static_cast<std::uint8_t>(1 + p % 10);
  EXPECT_EQ(garmentTableHash(a), garmentTableHash(b));
  std::swap(b[0], b[1]);
  EXPECT_NE(garmentTableHash(a), garmentTableHash(b));
}

TEST(DatabaseRoundTrip, WritingIsDeterministicAndStreamingGivesTheSameBytes) {
  const auto first = serialised(syntheticWriter(20));
  const auto second = serialised(syntheticWriter(20));
  EXPECT_EQ(first, second);

  std::vector<std::byte> streamed;
  int pieces = 0;
  const Status s = syntheticWriter(20).serialise([&](std::span<const std::byte> piece) {
    streamed.insert(streamed.end(), piece.begin(), piece.end());
    ++pieces;
    return Status::ok();
  });
  ASSERT_TRUE(s.isOk()) << s.message();
  EXPECT_GT(pieces, 1);
  EXPECT_EQ(streamed, first);
  EXPECT_EQ(syntheticWriter(20).serialisedSize(), first.size());
}

TEST(DatabaseRoundTrip, SectionsStartOn64ByteBoundaries) {
  const auto bytes = serialised(syntheticWriter(5));
  for (std::uint32_t k = 0; k < testing::sectionCount(bytes); ++k)
    EXPECT_EQ(testing::readU64(bytes, 64 + 32 * k + 8) % 64, 0u) << "section " << k;
}

TEST(DatabaseRoundTrip, AnEmptyDatabaseOpens) {
  const auto bytes = serialised(DatabaseWriter(testing::testMetadata()));
  const auto db = openBytes(bytes);
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  EXPECT_EQ(db.view->size(), 0u);
}

TEST(DatabaseRoundTrip, CodesAndStumpsRoundTripWithPaddingBitsCleared) {
  DatabaseWriter w = syntheticWriter(4);
  std::vector<CodeStump> stumps(70);
  for (std::size_t n = 0; n < stumps.size(); ++n)
    stumps[n] = {static_cast<std::uint16_t>(n * 211 % 16000), static_cast<std::int32_t>(n) * 37 - 900};
  std::vector<std::byte> rows(4 * 16);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = static_cast<std::byte>(0xA5 ^ k);
  ASSERT_TRUE(w.setCodes(stumps, 16, rows).isOk());
  const auto bytes = serialised(w);
  const auto db = openBytes(bytes);
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  const DatabaseView& view = *db.view;
  ASSERT_TRUE(view.hasCodes());
  EXPECT_EQ(view.codeBits(), 70u);
  EXPECT_EQ(view.codeStride(), 16u);
  for (std::uint32_t n = 0; n < 70; ++n) {
    EXPECT_EQ(view.stumpFeature(n), stumps[n].feature);
    EXPECT_EQ(view.stumpThreshold(n), stumps[n].threshold);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const auto row = view.code(i);
    for (std::size_t bit = 0; bit < 128; ++bit) {
      const bool want = bit < 70 && ((std::to_integer<unsigned>(rows[i * 16 + bit / 8]) >> (bit % 8)) & 1u);
      EXPECT_EQ(((std::to_integer<unsigned>(row[bit / 8]) >> (bit % 8)) & 1u) != 0, want) << i << " " << bit;
    }
  }
}

TEST(DatabaseWriter, RefusesValuesOutsideTheFixedPointNamingTheField) {
  DatabaseWriter w(testing::testMetadata());
  DatabaseEntry e = syntheticEntry(0);
  e.pose[dof::finger(1, 2)] = 4.f;
  Status s = w.add(e);
  EXPECT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("finger angle q[12]"), std::string::npos) << s.message();

  e = syntheticEntry(0);
  e.tiny.at(3, 4) = kColourCount + 1;
  s = w.add(e);
  EXPECT_NE(s.message().find("pixel 163"), std::string::npos) << s.message();

  e = syntheticEntry(0);
  e.geometry.cropHalfSize = -1.f;
  EXPECT_NE(w.add(e).message().find("cropHalfSize"), std::string::npos);
  e = syntheticEntry(0);
  e.pose[dof::kRy] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(w.add(e).message().find("rotation q[4]"), std::string::npos);
  e = syntheticEntry(0);
  e.centroids.pixelCount[7] = 3;
  e.centroids.position[7] = Vec2f(41.f, 2.f);
  EXPECT_NE(w.add(e).message().find("centroid of patch 8.x"), std::string::npos);
  EXPECT_EQ(w.size(), 0u);

  std::vector<CodeStump> stumps(65);
  EXPECT_FALSE(w.setCodes(stumps, 8, {}).isOk());  // 65 bits do not fit 8 bytes
}

TEST(DatabaseWriter, OverlongMetadataFailsSerialisation) {
  DatabaseMetadata m = testing::testMetadata();
  m.description.assign(70000, 'x');
  const auto bytes = DatabaseWriter(m).serialise();
  ASSERT_FALSE(bytes.isOk());
  EXPECT_NE(bytes.message().find("description"), std::string::npos);
}

}  // namespace
}  // namespace chromocap

namespace chromocap {
namespace {

// The bytes of a fixed small database, pinned: the format may not change by accident, and a
// file written on one architecture is byte-identical to one written on another (this test also
// runs on aarch64 and armhf). Update the constant only together with kFormatVersion or with a
// deliberate, documented change to the writer (version 2: run-length tiny records).
TEST(DatabaseGolden, AFixedDatabaseHasFixedBytes) {
  DatabaseWriter w(testing::testMetadata());
  for (int i = 0; i < 4; ++i) {
    DatabaseEntry e;
    for (int k = dof::kFirstFinger; k < kDofCount; ++k) e.pose[k] = 0.01f * static_cast<float>(k * (i + 1));
    e.pose[dof::kRx + i % 3] = 0.25f * static_cast<float>(i + 1);
    e.geometry = EntryGeometry{Vec2f(10.5f + i, 30.25f), 80.f + i, -2.5f};
    for (int p = 0; p < kTinyPixels; p += 7) e.tiny.ids[static_cast<std::size_t>(p)] = static_cast<std::uint8_t>(1 + (p + i) % 10);
    e.centroids.position[3] = Vec2f(5.25f, 6.5f);
    e.centroids.pixelCount[3] = static_cast<std::uint16_t>(12 + i);
    ASSERT_TRUE(w.add(e).isOk());
  }
  const auto bytes = serialised(w);
  EXPECT_EQ(bytes.size(), 3056u);
  EXPECT_EQ(crc32c(bytes), 0xE1100B38u) << std::hex << crc32c(bytes);
}

}  // namespace
}  // namespace chromocap
