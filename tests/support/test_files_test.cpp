// The shared test helpers do what the tests that use them rely on: a folder of the test's own
// that is gone afterwards, files written and read back whole, JSON lines parsed line by line
// with blank lines skipped, the garment paths under the source tree.
#include "json_lines.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace chromocap::testing {
namespace {

TEST(TestFiles, ATempDirIsTheTestsOwnAndIsRemovedWithItsFiles) {
  std::filesystem::path kept;
  {
    TempDir dir;
    kept = dir.path;
    EXPECT_TRUE(std::filesystem::is_directory(dir.path));
    EXPECT_EQ(dir.path.filename().string().rfind("cc_TestFiles.ATempDir", 0), 0u);
    EXPECT_LT(dir.file("notify").size(), 100u);  // a Unix socket's path fits sun_path
    writeText(dir.file("a.txt"), "one\ntwo\n");
    EXPECT_EQ(readAll(dir.file("a.txt")), "one\ntwo\n");
    TempDir again;  // a second one in the same test starts empty
    EXPECT_FALSE(std::filesystem::exists(again.file("a.txt")));
  }
  EXPECT_FALSE(std::filesystem::exists(kept));
  EXPECT_EQ(readAll(kept / "a.txt"), "");
}

TEST(TestFiles, JsonLinesAreReadOneObjectALineSkippingBlankLines) {
  TempDir dir;
  writeText(dir.file("x.jsonl"), "{\"frame\":0,\"found\":true}\n\n{\"frame\":1,\"found\":false}\n");
  const std::vector<nlohmann::json> lines = readJsonLines(dir.file("x.jsonl"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].at("frame").get<int>(), 1);
  EXPECT_FALSE(lines[1].at("found").get<bool>());
  writeText(dir.file("bad.jsonl"), "{\"frame\":0}\n{\"frame\":\n");
  EXPECT_THROW(readJsonLines(dir.file("bad.jsonl")), nlohmann::json::parse_error);
  EXPECT_TRUE(readJsonLines(dir.file("missing.jsonl")).empty());
}

TEST(TestFiles, GarmentsAreUnderTheSourceTree) {
  ASSERT_FALSE(env("CHROMOCAP_SOURCE_DIR").empty());
  EXPECT_TRUE(std::filesystem::exists(garmentPath("glove20.garment"))) << garmentPath("glove20.garment");
  EXPECT_EQ(env("CHROMOCAP_SURELY_NOT_SET_ANYWHERE"), "");
}

}  // namespace
}  // namespace chromocap::testing
