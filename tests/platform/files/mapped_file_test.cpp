// Mapping files and opening databases on them: the bytes are the file's, errors name the
// path, and the database view outlives moves of its owner.
#include "files_test_support.h"

#include "chromocap/database_writer.h"
#include "chromocap/platform/atomic_file.h"
#include "chromocap/platform/mapped_file.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace chromocap::platform {
namespace {

using testing::ScratchDir;
using testing::slurp;
using testing::spit;

DatabaseWriter smallDatabase(int entries) {
  DatabaseMetadata m;
  m.garmentName = "test glove";
  m.referenceDepthMm = 500.f;
  m.handLengthMm = 190.f;  // the reader refuses a hand length outside 50..500 mm
  DatabaseWriter w(m);
  for (int i = 0; i < entries; ++i) {
    DatabaseEntry e;
    e.pose[dof::finger(2, 0)] = 0.1f * static_cast<float>(i);
    e.tiny.at(i % kTinySize, 3) = static_cast<std::uint8_t>(1 + i % kColourCount);
    e.geometry.cropHalfSize = 50.f + static_cast<float>(i);
    EXPECT_TRUE(w.add(e).isOk());
  }
  return w;
}

TEST(MappedFile, MapsTheFileContent) {
  ScratchDir dir;
  const std::string path = dir.file("a.bin");
  spit(path, "0123456789");
  auto file = MappedFile::open(path);
  ASSERT_TRUE(file.isOk()) << file.message();
  ASSERT_EQ(file->bytes().size(), 10u);
  EXPECT_EQ(static_cast<char>(file->bytes()[7]), '7');
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(file->bytes().data()) % 4096, 0u);
  EXPECT_EQ(file->path(), path);
}

TEST(MappedFile, MovingKeepsTheMappingAndEmptiesTheSource) {
  ScratchDir dir;
  spit(dir.file("a.bin"), "abc");
  auto file = MappedFile::open(dir.file("a.bin"));
  ASSERT_TRUE(file.isOk());
  const std::byte* data = file->bytes().data();
  MappedFile moved = std::move(file).value();
  EXPECT_EQ(moved.bytes().data(), data);
  EXPECT_EQ(static_cast<char>(moved.bytes()[2]), 'c');
  MappedFile other = std::move(moved);
  EXPECT_TRUE(moved.bytes().empty());  // NOLINT(bugprone-use-after-move): the contract under test
  EXPECT_EQ(other.bytes().data(), data);
}

TEST(MappedFile, AnEmptyFileMapsToAnEmptySpan) {
  ScratchDir dir;
  spit(dir.file("empty"), "");
  auto file = MappedFile::open(dir.file("empty"));
  ASSERT_TRUE(file.isOk()) << file.message();
  EXPECT_TRUE(file->bytes().empty());
}

TEST(MappedFile, AMissingFileIsNamedWithTheReason) {
  ScratchDir dir;
  const std::string path = dir.file("missing.chromodb");
  auto file = MappedFile::open(path);
  ASSERT_FALSE(file.isOk());
  EXPECT_EQ(file.message(), path + ": cannot open: No such file or directory");
}

TEST(MappedFile, ADirectoryIsRefused) {
  ScratchDir dir;
  auto file = MappedFile::open(dir.path().string());
  ASSERT_FALSE(file.isOk());
  EXPECT_NE(file.message().find(dir.path().string()), std::string::npos);
}

TEST(OpenDatabase, ReadsWhatTheWriterWroteThroughTheMapping) {
  ScratchDir dir;
  const std::string path = dir.file("db.chromodb");
  const DatabaseWriter writer = smallDatabase(12);
  ASSERT_TRUE(writeDatabaseFile(path, writer).isOk());
  EXPECT_EQ(std::filesystem::file_size(path), writer.serialisedSize());
  EXPECT_EQ(dir.names(), std::vector<std::string>{"db.chromodb"});

  for (Verify verify : {Verify::Full, Verify::HeaderOnly}) {
    auto db = openDatabase(path, verify);
    ASSERT_TRUE(db.isOk()) << db.message();
    DatabaseFile owner = std::move(db).value();  // the view must survive the move
    const DatabaseView& view = owner.view();
    ASSERT_EQ(view.size(), 12u);
    EXPECT_EQ(view.metadata().garmentName, "test glove");
    EXPECT_EQ(view.sourceName(), path);
    EXPECT_NEAR(view.pose(7)[dof::finger(2, 0)], 0.7f, 1e-4f);
    EXPECT_NEAR(view.geometry(11).cropHalfSize, 61.f, 1e-4f);
    TinyImage tiny;
    view.tinyImage(5, tiny);
    EXPECT_EQ(tiny.at(5, 3), 6);
  }
}

TEST(OpenDatabase, RefusalsNameThePath) {
  ScratchDir dir;
  const std::string path = dir.file("db.chromodb");
  auto missing = openDatabase(path);
  ASSERT_FALSE(missing.isOk());
  EXPECT_EQ(missing.message(), path + ": cannot open: No such file or directory");

  ASSERT_TRUE(writeDatabaseFile(path, smallDatabase(4)).isOk());
  const std::string whole = slurp(path);
  spit(path, whole.substr(0, whole.size() - 100));
  auto truncated = openDatabase(path);
  ASSERT_FALSE(truncated.isOk());
  EXPECT_EQ(truncated.message().rfind(path + ": truncated: ", 0), 0u) << truncated.message();

  spit(path, "");
  auto empty = openDatabase(path);
  ASSERT_FALSE(empty.isOk());
  EXPECT_EQ(empty.message(), path + ": empty file");
}

}  // namespace
}  // namespace chromocap::platform
