// A truncated, corrupt or foreign file is refused with a message that names the file and what
// is wrong (issue 2, §4.1), before any entry is read.
#include "database_test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

namespace chromocap {
namespace {

using dbformat::SectionId;
using testing::directoryEntry;
using testing::openBytes;
using testing::resealHeader;
using testing::resealSection;
using testing::sectionOffset;
using testing::sectionSize;
using testing::serialised;
using testing::syntheticWriter;

std::vector<std::byte> goodFile(bool withCodes = false) {
  DatabaseWriter w = syntheticWriter(6);
  if (withCodes) {
    std::vector<CodeStump> stumps(64, CodeStump{5, 7});
    std::vector<std::byte> rows(6 * 8, std::byte{0x3C});
    EXPECT_TRUE(w.setCodes(stumps, 8, rows).isOk());
  }
  return serialised(w);
}

// Opens the bytes, expects a refusal whose message starts with the source name and contains
// `what`.
void expectRefused(const std::vector<std::byte>& bytes, const std::string& what, Verify verify = Verify::Full) {
  const auto db = openBytes(bytes, verify);
  ASSERT_FALSE(db.view.isOk()) << "accepted a file that should fail with: " << what;
  EXPECT_EQ(db.view.message().rfind("db.chromodb: ", 0), 0u) << db.view.message();
  EXPECT_NE(db.view.message().find(what), std::string::npos) << db.view.message();
}

TEST(DatabaseRefusal, EmptyFile) { expectRefused({}, "db.chromodb: empty file"); }

TEST(DatabaseRefusal, ForeignFile) {
  std::vector<std::byte> png(4096, std::byte{0});
  const char sig[] = "\x89PNG\r\n\x1a\n";
  for (int k = 0; k < 8; ++k) png[static_cast<std::size_t>(k)] = static_cast<std::byte>(sig[k]);
  expectRefused(png, "not a chromocap database (bad magic)");
  expectRefused({std::byte{'C'}, std::byte{'X'}}, "bad magic");
}

TEST(DatabaseRefusal, TruncatedAtEveryKindOfCutPoint) {
  const auto good = goodFile(true);
  std::vector<std::size_t> cuts = {1, 7, 8, 31, 63, 64, 65, 100, 64 + 32 * 7 - 1};
  for (SectionId id : {SectionId::kMetadata, SectionId::kPoses, SectionId::kTinyIndex, SectionId::kTiny,
                       SectionId::kCentroids, SectionId::kCodes, SectionId::kStumps}) {
    const std::uint64_t start = sectionOffset(good, id), end = start + sectionSize(good, id);
    cuts.insert(cuts.end(), {static_cast<std::size_t>(start + 1), static_cast<std::size_t>((start + end) / 2),
                             static_cast<std::size_t>(end - 1)});
  }
  cuts.push_back(good.size() - 1);
  for (std::size_t cut : cuts) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    expectRefused(std::vector<std::byte>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut)),
                  "truncated: ");
  }
}

TEST(DatabaseRefusal, TruncationMessageSaysWhereTheSectionEnds) {
  auto bytes = goodFile();
  const std::uint64_t end = sectionOffset(bytes, SectionId::kTiny) + sectionSize(bytes, SectionId::kTiny);
  bytes.resize(static_cast<std::size_t>(end - 10));
  // The sections after 'tiny' are cut off too; the first one that does not fit is named.
  expectRefused(bytes, "truncated: section 'tiny' ends at " + std::to_string(end) + " but the file has " +
                           std::to_string(end - 10) + " bytes");
}

TEST(DatabaseRefusal, NewerVersion) {
  auto bytes = goodFile();
  testing::writeU32(bytes, 8, 7);  // no reseal: a newer layout need not share our checksum
  expectRefused(bytes, "version 7 is newer than this build (2)");
  testing::writeU32(bytes, 8, 0);
  expectRefused(bytes, "version 0 is not a valid");
}

TEST(DatabaseRefusal, VersionOneAsksForARebuild) {
  auto bytes = goodFile();
  testing::writeU32(bytes, 8, 1);
  resealHeader(bytes);
  expectRefused(bytes, "version 1 is no longer read by this build (2): rebuild the database");
}

TEST(DatabaseRefusal, FlippedByteInEverySection) {
  const auto good = goodFile(true);
  for (SectionId id : {SectionId::kMetadata, SectionId::kPoses, SectionId::kTinyIndex, SectionId::kTiny,
                       SectionId::kCentroids, SectionId::kCodes, SectionId::kStumps}) {
    const std::string name(dbformat::sectionName(id));
    SCOPED_TRACE(name);
    auto bytes = good;
    const std::uint64_t at = sectionOffset(bytes, id) + sectionSize(bytes, id) / 2;
    bytes[at] ^= std::byte{0x10};
    expectRefused(bytes, "checksum mismatch in section '" + name + "'");
  }
}

TEST(DatabaseRefusal, FlippedByteInTheHeader) {
  auto bytes = goodFile();
  bytes[40] ^= std::byte{1};  // a reserved byte: only the checksum can notice
  expectRefused(bytes, "header checksum mismatch");
  bytes = goodFile();
  bytes[64 + 32 + 24] ^= std::byte{1};  // a section checksum in the directory
  expectRefused(bytes, "header checksum mismatch");
}

// Where entry i's tiny record starts, from the index.
std::size_t tinyRecordStart(const std::vector<std::byte>& bytes, std::size_t i) {
  if (i == 0) return static_cast<std::size_t>(sectionOffset(bytes, SectionId::kTiny));
  return static_cast<std::size_t>(sectionOffset(bytes, SectionId::kTiny) +
                                  testing::readU32(bytes, sectionOffset(bytes, SectionId::kTinyIndex) + 4 * (i - 1)));
}

// The first run byte of entry i's first non-empty row, and that row.
std::pair<std::size_t, int> firstRunByte(const std::vector<std::byte>& bytes, std::size_t i) {
  std::size_t at = tinyRecordStart(bytes, i);
  int row = 0;
  while (bytes[at] == std::byte{0xFF}) ++at, ++row;
  return {at + 2, row};
}

TEST(DatabaseRefusal, HeaderOnlySkipsEntrySectionsButStaysMemorySafe) {
  auto bytes = goodFile();
  const auto [run, row] = firstRunByte(bytes, 0);
  bytes[run] = std::byte{0xF0};  // colour id 15
  expectRefused(bytes, "checksum mismatch in section 'tiny'");
  // A corrupt index too: entry 2 claims to end far beyond the section.
  testing::writeU32(bytes, static_cast<std::size_t>(sectionOffset(bytes, SectionId::kTinyIndex)) + 8, 0xFFFFFFF0u);
  const auto db = openBytes(bytes, Verify::HeaderOnly);
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  TinyImage image;
  const std::byte* section = db.bytes->span().data() + sectionOffset(bytes, SectionId::kTiny);
  for (std::size_t i = 0; i < db.view->size(); ++i) {
    const auto record = db.view->tinyRecord(i);
    EXPECT_GE(record.data(), section) << i;
    EXPECT_LE(record.data() + record.size(), section + sectionSize(bytes, SectionId::kTiny)) << i;
    db.view->tinyImage(i, image);
    for (std::uint8_t id : image.ids) ASSERT_LE(id, kColourCount) << i;
  }
  // Entry 0 decodes as the rows before the damage and background from there on.
  db.view->tinyImage(0, image);
  for (int x = 0; x < kTinySize; ++x) EXPECT_EQ(image.at(x, row), kBackground);
  // Metadata is small: it is always verified.
  bytes[sectionOffset(bytes, SectionId::kMetadata) + 3] ^= std::byte{4};
  expectRefused(bytes, "checksum mismatch in section 'metadata'", Verify::HeaderOnly);
}

TEST(DatabaseRefusal, MalformedTinyRecordBehindAValidChecksum) {
  const auto good = goodFile();
  auto bytes = good;
  auto [run, row] = firstRunByte(bytes, 2);
  const int x0 = std::to_integer<int>(bytes[run - 2]);
  bytes[run] = (bytes[run] & std::byte{0x0F}) | std::byte{0xB0};
  resealSection(bytes, SectionId::kTiny);
  expectRefused(bytes, "entry 2: malformed tiny record, row " + std::to_string(row) +
                           ": invalid colour id 11 at column " + std::to_string(x0));
  for (unsigned id = 12; id <= 15; ++id) {
    bytes = good;
    std::tie(run, row) = firstRunByte(bytes, 5);
    bytes[run] = (bytes[run] & std::byte{0x0F}) | static_cast<std::byte>(id << 4);
    resealSection(bytes, SectionId::kTiny);
    expectRefused(bytes, "entry 5: malformed tiny record, row " + std::to_string(row) + ": invalid colour id " +
                             std::to_string(id));
  }
  // Id 10 is the largest valid one.
  bytes = good;
  std::tie(run, row) = firstRunByte(bytes, 1);
  bytes[run] = (bytes[run] & std::byte{0x0F}) | std::byte{0xA0};
  resealSection(bytes, SectionId::kTiny);
  EXPECT_TRUE(openBytes(bytes).view.isOk());
}

TEST(DatabaseRefusal, TinyIndexThatDisagreesWithTheRecords) {
  const auto good = goodFile();
  const std::size_t index = static_cast<std::size_t>(sectionOffset(good, SectionId::kTinyIndex));
  // Entry 1 would end before it starts.
  auto bytes = good;
  const std::uint32_t end0 = testing::readU32(bytes, index);
  testing::writeU32(bytes, index + 4, end0 - 1);
  resealSection(bytes, SectionId::kTinyIndex);
  expectRefused(bytes, "entry 1: its tiny record spans bytes " + std::to_string(end0) + ".." +
                           std::to_string(end0 - 1) + " of section 'tiny', not 40..1680 bytes (section 'tiny_index')");
  // One byte moved from entry 1 to entry 0: entry 0 has a byte after row 39.
  bytes = good;
  testing::writeU32(bytes, index, testing::readU32(bytes, index) + 1);
  resealSection(bytes, SectionId::kTinyIndex);
  expectRefused(bytes, "entry 0: malformed tiny record, 1 bytes after row 39");
  // The last end must be the section's size, checked even by HeaderOnly.
  bytes = good;
  const std::size_t last = index + 4 * 5;
  testing::writeU32(bytes, last, testing::readU32(bytes, last) - 1);
  resealSection(bytes, SectionId::kTinyIndex);
  const std::string size = std::to_string(sectionSize(bytes, SectionId::kTiny));
  expectRefused(bytes, "section 'tiny_index' ends at " + std::to_string(testing::readU32(bytes, last)) +
                           " but section 'tiny' holds " + size + " bytes", Verify::HeaderOnly);
}

TEST(DatabaseRefusal, OffsetPastTheEnd) {
  auto bytes = goodFile();
  const std::size_t dir = directoryEntry(bytes, SectionId::kCentroids);
  testing::writeU64(bytes, dir + 8, (bytes.size() + 64) / 64 * 64 + 64);
  resealHeader(bytes);
  expectRefused(bytes, "truncated: section 'centroids' starts at");
}

TEST(DatabaseRefusal, SizeThatWouldOverflowOffsetPlusSize) {
  auto bytes = goodFile();
  const std::size_t dir = directoryEntry(bytes, SectionId::kCentroids);
  testing::writeU64(bytes, dir + 16, ~std::uint64_t{0} - 20);
  resealHeader(bytes);
  expectRefused(bytes, "truncated: section 'centroids' claims 18446744073709551595 bytes");
}

TEST(DatabaseRefusal, EntryCountsThatOverflowSizeComputations) {
  auto bytes = goodFile();
  testing::writeU64(bytes, 16, std::uint64_t{1} << 62);  // * 800 wraps around 64 bits
  resealHeader(bytes);
  expectRefused(bytes, "entry count 4611686018427387904 exceeds the limit");
  testing::writeU64(bytes, 16, 0xFFFFFFFFull);
  resealHeader(bytes);
  expectRefused(bytes, "section 'poses' holds 6 records for 4294967295 entries");
  testing::writeU64(bytes, 16, 5);
  resealHeader(bytes);
  expectRefused(bytes, "holds 6 records for 5 entries");
}

TEST(DatabaseRefusal, MisalignedSectionAndBuffer) {
  auto bytes = goodFile();
  const std::size_t dir = directoryEntry(bytes, SectionId::kTiny);
  testing::writeU64(bytes, dir + 8, testing::readU64(bytes, dir + 8) + 8);
  resealHeader(bytes);
  expectRefused(bytes, "section 'tiny' at offset");
  expectRefused(bytes, "is not 64-byte aligned");

  const auto good = goodFile();
  const testing::AlignedBytes shifted(good, 4);
  const auto view = DatabaseView::open(shifted.span(), "db.chromodb");
  ASSERT_FALSE(view.isOk());
  EXPECT_NE(view.message().find("not 8-byte aligned"), std::string::npos) << view.message();
}

TEST(DatabaseRefusal, WrongRecordSizeMissingOrDuplicateSections) {
  auto bytes = goodFile();
  std::size_t dir = directoryEntry(bytes, SectionId::kPoses);
  testing::writeU32(bytes, dir + 4, 8);  // 6 * 56 bytes are also 42 records of 8
  resealHeader(bytes);
  expectRefused(bytes, "section 'poses' has 8-byte records, this build reads 56");

  bytes = goodFile();
  dir = directoryEntry(bytes, SectionId::kCentroids);
  testing::writeU32(bytes, dir, 99);
  resealHeader(bytes);
  expectRefused(bytes, "missing section 'centroids'");

  bytes = goodFile();
  testing::writeU32(bytes, directoryEntry(bytes, SectionId::kCentroids), 3);  // a second 'tiny'
  resealHeader(bytes);
  expectRefused(bytes, "section 'tiny' appears twice");

  bytes = goodFile(true);
  testing::writeU32(bytes, directoryEntry(bytes, SectionId::kStumps), 77);
  resealHeader(bytes);
  expectRefused(bytes, "section 'codes' without 'stumps'");
}

TEST(DatabaseRefusal, OverlappingSections) {
  auto bytes = goodFile();
  const std::size_t dir = directoryEntry(bytes, SectionId::kTiny);
  testing::writeU64(bytes, dir + 8, sectionOffset(bytes, SectionId::kPoses));
  resealHeader(bytes);
  expectRefused(bytes, "overlaps the header or the section before it");
}

TEST(DatabaseRefusal, ForeignTinySizeInTheMetadata) {
  auto bytes = goodFile();
  testing::writeU32(bytes, static_cast<std::size_t>(sectionOffset(bytes, SectionId::kMetadata)), 32);
  resealSection(bytes, SectionId::kMetadata);
  expectRefused(bytes, "tiny images are 32x32, this build uses 40x40");
}

TEST(DatabaseRefusal, DatabaseWithoutCodesSaysSo) {
  const auto db = openBytes(goodFile());
  ASSERT_TRUE(db.view.isOk());
  EXPECT_FALSE(db.view->hasCodes());
  EXPECT_EQ(db.view->codeBits(), 0u);
  EXPECT_TRUE(db.view->codeRows().empty());
}

}  // namespace
}  // namespace chromocap

namespace chromocap {
namespace {

// Issue 10 point 9: a metadata value that is NaN, infinite or absurd is refused behind a valid
// checksum, with the field named (the CRC path used to let a NaN hand length through).
TEST(DatabaseRefusal, MetadataOutOfRangeBehindAValidChecksum) {
  namespace meta = dbformat::meta;
  struct Case { std::size_t offset; bool f32; double value; const char* field; };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const Case& c : {Case{meta::kHandLength, true, nan, "hand length (mm) is nan"},
                        Case{meta::kHandLength, true, -190, "hand length (mm)"},
                        Case{meta::kHandLength, true, 1e9, "hand length (mm)"},
                        Case{meta::kReferenceDepth, true, nan, "reference depth (mm) is nan"},
                        Case{meta::kReferenceDepth, true, 0, "reference depth (mm)"},
                        Case{meta::kReferenceDepth, true, inf, "reference depth (mm)"},
                        Case{meta::kFx, false, nan, "render camera fx (px)"},
                        Case{meta::kFy, false, -1, "render camera fy (px)"},
                        Case{meta::kCx, false, inf, "render camera cx (px)"},
                        Case{meta::kCy, false, 1e7, "render camera cy (px)"},
                        Case{meta::kDistortion + 16, false, nan, "render camera distortion[2]"}}) {
    SCOPED_TRACE(c.field);
    auto bytes = goodFile();
    const std::size_t at = static_cast<std::size_t>(sectionOffset(bytes, SectionId::kMetadata)) + c.offset;
    if (c.f32) {
      const auto v = static_cast<float>(c.value);
      std::memcpy(&bytes[at], &v, 4);  // little-endian hosts and targets only (the format's order)
    } else {
      std::memcpy(&bytes[at], &c.value, 8);
    }
    resealSection(bytes, SectionId::kMetadata);
    expectRefused(bytes, std::string("metadata: ") + c.field, Verify::HeaderOnly);
  }
  for (std::uint32_t side : {0u, 16385u, 0x8000'0000u}) {
    auto bytes = goodFile();
    testing::writeU32(bytes, static_cast<std::size_t>(sectionOffset(bytes, SectionId::kMetadata)) + meta::kWidth, side);
    resealSection(bytes, SectionId::kMetadata);
    expectRefused(bytes, "metadata: render camera size", Verify::HeaderOnly);
  }
}

// The writer refuses to seal what the reader would refuse.
TEST(DatabaseRefusal, WriterRefusesOutOfRangeMetadata) {
  DatabaseMetadata m = testing::testMetadata();
  m.handLengthMm = std::numeric_limits<float>::quiet_NaN();
  DatabaseWriter w(m);
  ASSERT_TRUE(w.add(testing::syntheticEntry(0)).isOk());
  const auto bytes = w.serialise();
  ASSERT_FALSE(bytes.isOk());
  EXPECT_NE(bytes.message().find("hand length (mm) is nan"), std::string::npos) << bytes.message();
}

}  // namespace
}  // namespace chromocap
