// The builder's output appears complete or not at all, and a failed write never damages the
// database that was there before.
#include "files_test_support.h"

#include "chromocap/platform/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace chromocap::platform {
namespace {

using testing::asBytes;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporaryFile) {
  ScratchDir dir;
  const std::string path = dir.file("out.bin");
  const Status s = writeFileAtomically(path, asBytes("hello, glove"));
  ASSERT_TRUE(s.isOk()) << s.message();
  EXPECT_EQ(slurp(path), "hello, glove");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  ScratchDir dir;
  const std::string path = dir.file("out.bin");
  spit(path, "old content that is longer");
  ASSERT_TRUE(writeFileAtomically(path, asBytes("new")).isOk());
  EXPECT_EQ(slurp(path), "new");
}

TEST(AtomicFile, StreamsPiecesInOrder) {
  ScratchDir dir;
  const std::string path = dir.file("out.bin");
  const Status s = writeFileAtomically(path, [](const ByteSink& sink) -> Status {
    for (const char* piece : {"ab", "", "cde", "f"})
      if (Status r = sink(asBytes(piece)); !r) return r;
    return Status::ok();
  });
  ASSERT_TRUE(s.isOk()) << s.message();
  EXPECT_EQ(slurp(path), "abcdef");
}

TEST(AtomicFile, AFailureMidStreamLeavesTheOldFileAndNoTemporary) {
  ScratchDir dir;
  const std::string path = dir.file("db.chromodb");
  spit(path, "the previous database");
  const Status s = writeFileAtomically(path, [](const ByteSink& sink) -> Status {
    if (Status r = sink(asBytes("half of a new file")); !r) return r;
    return Status::error("renderer crashed");  // injected failure after some bytes went out
  });
  ASSERT_FALSE(s.isOk());
  EXPECT_EQ(s.message(), "renderer crashed");
  EXPECT_EQ(slurp(path), "the previous database");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"db.chromodb"});
}

TEST(AtomicFile, AFailedRenameLeavesTheTargetAndNoTemporary) {
  ScratchDir dir;
  const std::string path = dir.file("occupied");
  std::filesystem::create_directory(path);
  spit(path + "/inside", "x");
  const Status s = writeFileAtomically(path, asBytes("data"));
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.message().find(path + ": cannot rename from " + path + ".tmp."), std::string::npos) << s.message();
  EXPECT_TRUE(std::filesystem::is_directory(path));
  EXPECT_EQ(slurp(path + "/inside"), "x");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"occupied"});
}

TEST(AtomicFile, AMissingDirectoryIsNamedInTheError) {
  ScratchDir dir;
  const std::string path = dir.file("no/such/dir/out.bin");
  const Status s = writeFileAtomically(path, asBytes("data"));
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.message().find(path + ".tmp."), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("No such file or directory"), std::string::npos) << s.message();
  EXPECT_TRUE(dir.names().empty());
}

}  // namespace
}  // namespace chromocap::platform
