// A database changed on disk under its mapping (issue 10 points 7 and 9): truncated in place,
// written in place, or replaced by rename. Truncation must not SIGBUS the process; check()
// must say what happened; a rename leaves the mapped bytes intact.
#include "files_test_support.h"

#include "chromocap/database_writer.h"
#include "chromocap/platform/atomic_file.h"
#include "chromocap/platform/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace chromocap::platform {
namespace {

using testing::ScratchDir;

// A few hundred KB, so that truncating leaves many whole pages past the end.
DatabaseWriter database(int entries, float handLengthMm = 190.f) {
  DatabaseMetadata m;
  m.garmentName = "test glove";
  m.referenceDepthMm = 500.f;
  m.handLengthMm = handLengthMm;
  DatabaseWriter w(m);
  for (int i = 0; i < entries; ++i) {
    DatabaseEntry e;
    e.pose[dof::finger(1, 1)] = 0.001f * static_cast<float>(i);
    for (int x = 0; x < kTinySize; x += 3) e.tiny.at(x, (i + x) % kTinySize) = static_cast<std::uint8_t>(1 + (i + x) % kColourCount);
    EXPECT_TRUE(w.add(e).isOk());
  }
  return w;
}

unsigned sumOf(std::span<const std::byte> bytes) {
  unsigned sum = 0;
  for (std::byte b : bytes) sum += std::to_integer<unsigned>(b);
  return sum;
}

TEST(MappedFileChanges, TruncatedWhileMappedReadsZerosInsteadOfSigbusAndIsReported) {
  ScratchDir dir;
  const std::string path = dir.file("db.chromodb");
  ASSERT_TRUE(writeDatabaseFile(path, database(3000)).isOk());
  auto opened = openDatabase(path, Verify::HeaderOnly);
  ASSERT_TRUE(opened.isOk()) << opened.message();
  const DatabaseFile db = std::move(opened).value();
  const auto bytes = db.file().bytes();
  ASSERT_GT(bytes.size(), 64u * 4096) << "the test needs pages past the cut";
  EXPECT_TRUE(db.file().check()) << db.file().check().message();

  std::filesystem::resize_file(path, 1000);  // what `truncate -s 1000` or a half-done copy does
  const Status shorter = db.file().check();
  ASSERT_FALSE(shorter);
  EXPECT_EQ(shorter.message(), path + ": truncated while mapped (1000 bytes, " + std::to_string(bytes.size()) +
                                   " mapped)");
  // Every byte is still readable: the pages past the end fault, the guard maps zeros there.
  (void)sumOf(bytes);
  EXPECT_EQ(bytes[bytes.size() - 1], std::byte{0});
  const Status faulted = db.file().check();
  ASSERT_FALSE(faulted);
  EXPECT_EQ(faulted.message(), path + ": truncated while mapped: the mapping now reads zeros");
  // The validated view's accessors stay memory-safe on the zeroed sections.
  TinyImage tiny;
  for (std::size_t i = 0; i < db.view().size(); ++i) {
    (void)db.view().pose(i);
    db.view().tinyImage(i, tiny);
  }
}

TEST(MappedFileChanges, WrittenInPlaceIsReported) {
  ScratchDir dir;
  const std::string path = dir.file("db.chromodb");
  ASSERT_TRUE(writeDatabaseFile(path, database(50)).isOk());
  auto db = openDatabase(path);
  ASSERT_TRUE(db.isOk()) << db.message();
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x55');
  }
  const Status s = db->file().check();
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), path + ": written while mapped (its bytes may no longer be the ones verified)");
}

TEST(MappedFileChanges, ReplacedByRenameKeepsTheOldBytesAndSaysSo) {
  ScratchDir dir;
  const std::string path = dir.file("db.chromodb");
  ASSERT_TRUE(writeDatabaseFile(path, database(50)).isOk());
  auto db = openDatabase(path);
  ASSERT_TRUE(db.isOk()) << db.message();
  EXPECT_FALSE(db->file().replacedOnDisk());
  ASSERT_TRUE(writeDatabaseFile(path, database(80, 180.f)).isOk());  // atomic: temp file + rename
  EXPECT_TRUE(db->file().check()) << db->file().check().message();
  EXPECT_TRUE(db->file().replacedOnDisk());
  EXPECT_EQ(db->view().size(), 50u);
  EXPECT_FLOAT_EQ(db->view().metadata().handLengthMm, 190.f);
  auto reopened = openDatabase(path);
  ASSERT_TRUE(reopened.isOk());
  EXPECT_EQ(reopened->view().size(), 80u);
}

// The guard catches only its own mappings: any other SIGBUS still ends the process (here a
// plain mmap of a truncated file, read after a guarded mapping installed the handler).
TEST(MappedFileChangesDeathTest, ASigbusOutsideAGuardedMappingStillKills) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ScratchDir dir;
  const std::string path = dir.file("other.bin");
  testing::spit(path, std::string(16 * 4096, 'x'));
  auto guarded = MappedFile::open(path);
  ASSERT_TRUE(guarded.isOk());
  EXPECT_DEATH(
      {
        const int fd = ::open(path.c_str(), O_RDONLY);
        auto* p = static_cast<const volatile char*>(::mmap(nullptr, 16 * 4096, PROT_READ, MAP_PRIVATE, fd, 0));
        if (::ftruncate(::open(path.c_str(), O_WRONLY), 0) != 0) _exit(0);
        (void)p[8 * 4096];
        _exit(0);  // reached only if the read did not fault: the death test then fails
      },
      "");
}

}  // namespace
}  // namespace chromocap::platform
