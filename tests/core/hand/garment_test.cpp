#include "chromocap/garment.h"

#include "chromocap/patch_layout.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace chromocap {
namespace {

// Replaces the first line starting with `prefix` by `replacement` (or deletes it when empty).
std::string editLine(const std::string& text, const std::string& prefix, const std::string& replacement) {
  const std::size_t at = text.find("\n" + prefix);
  EXPECT_NE(at, std::string::npos) << prefix;
  const std::size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + replacement + (replacement.empty() ? "" : "\n") + text.substr(end + 1);
}

int lineOf(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find("\n" + prefix);
  int line = 2;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

std::string errorOf(const std::string& text) {
  const Result<Garment> r = parseGarment(text, "glove.garment");
  EXPECT_FALSE(r.isOk());
  return r.message();
}

TEST(Garment, FormatThenParseRoundTrips) {
  const Result<Garment> back = parseGarment(formatGarment(defaultGlove()), "mem");
  ASSERT_TRUE(back.isOk()) << back.message();
  EXPECT_EQ(*back, defaultGlove());
  Garment other = defaultGlove();
  other.name = "other";
  std::swap(other.patchColour[0], other.patchColour[1]);
  other.albedo[4] = {1, 2, 3};
  const Result<Garment> back2 = parseGarment(formatGarment(other), "mem");
  ASSERT_TRUE(back2.isOk()) << back2.message();
  EXPECT_EQ(*back2, other);
  EXPECT_FALSE(*back2 == defaultGlove());
}

TEST(Garment, DefaultGloveEqualsTheDeployedFile) {
  const char* root = std::getenv("CHROMOCAP_SOURCE_DIR");
  ASSERT_NE(root, nullptr) << "CHROMOCAP_SOURCE_DIR is set by chromocap_add_test";
  const std::string path = std::string(root) + "/deploy/garments/glove20.garment";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  const Result<Garment> g = parseGarment(text.str(), path);
  ASSERT_TRUE(g.isOk()) << g.message();
  EXPECT_EQ(*g, defaultGlove());
}

// §3.3 and Figure 3-7: ten colours, each on two patches, and no fingertip shares its colour
// with a palm-side patch it could touch.
TEST(Garment, DefaultGloveSeparatesFingertipsFromThePalm) {
  const Garment& g = defaultGlove();
  std::array<int, kColourCount + 1> uses{};
  for (std::uint8_t c : g.patchColour) ++uses[c];
  for (int c = 1; c <= kColourCount; ++c) EXPECT_EQ(uses[static_cast<std::size_t>(c)], 2);
  for (int tip = 1; tip <= kPatchCount; ++tip) {
    if (!patch::isFingerTip(tip)) continue;
    for (int other = 1; other <= kPatchCount; ++other) {
      if (other == tip || g.patchColour[static_cast<std::size_t>(tip - 1)] !=
                              g.patchColour[static_cast<std::size_t>(other - 1)]) continue;
      EXPECT_FALSE(patch::isPalmSide(other)) << tip << " shares a colour with " << other;
      EXPECT_FALSE(patch::isFingerTip(other)) << tip << " shares a colour with " << other;
      if (other <= 10) {
        EXPECT_NE((other - 1) / 2, (tip - 1) / 2) << "same finger";
      }
    }
  }
  // Saturated colours: the largest channel far above the smallest.
  for (const auto& a : g.albedo) {
    EXPECT_GE(*std::max_element(a.begin(), a.end()) - *std::min_element(a.begin(), a.end()), 200);
  }
}

TEST(Garment, CommentsAndBlankLinesAreIgnored) {
  std::string text = "# a comment before the header\n\n" + formatGarment(defaultGlove());
  text = editLine(text, "patch 3 ", "patch 3 index-tip 6   # trailing comment");
  const Result<Garment> g = parseGarment(text, "mem");
  ASSERT_TRUE(g.isOk()) << g.message();
  EXPECT_EQ(*g, defaultGlove());
}

TEST(Garment, ErrorsNameTheSourceTheLineAndTheField) {
  const std::string good = formatGarment(defaultGlove());
  const int patchLine = lineOf(good, "patch 7 ");
  const std::string at = "glove.garment:" + std::to_string(patchLine) + ": ";
  EXPECT_EQ(errorOf(editLine(good, "patch 7 ", "patch 21 ring-tip 8")),
            at + "patch 21 out of range 1..20");
  EXPECT_EQ(errorOf(editLine(good, "patch 7 ", "patch 7 ring-tip 11")),
            at + "patch 7 colour 11 out of range 1..10");
  EXPECT_EQ(errorOf(editLine(good, "patch 7 ", "patch 7 ring-tip x")),
            at + "patch 7 colour 'x' is not an integer");
  EXPECT_EQ(errorOf(editLine(good, "patch 7 ", "patch 7 ringtip 8")),
            at + "patch 7 is named 'ring-tip', not 'ringtip'");
  EXPECT_EQ(errorOf(editLine(good, "patch 7 ", "patch 7 ring-tip")),
            at + "patch needs 3 fields: <id> <name> <colour id>");
  EXPECT_EQ(errorOf(editLine(good, "patch 7 ", "patch 3 index-tip 6")),
            at + "patch 3 assigned twice (first on line " +
                std::to_string(lineOf(good, "patch 3 ")) + ")");
  EXPECT_EQ(errorOf(editLine(good, "patch 7 ", "paint 7 ring-tip 8")),
            at + "unknown keyword 'paint'");
  const int colourLine = lineOf(good, "colour 2 ");
  EXPECT_EQ(errorOf(editLine(good, "colour 2 ", "colour 2 orange 230 256 0")),
            "glove.garment:" + std::to_string(colourLine) + ": colour 2 green 256 out of range 0..255");
  EXPECT_EQ(errorOf(editLine(good, "colour 2 ", "colour 1 orange 230 115 0")),
            "glove.garment:" + std::to_string(colourLine) + ": colour 1 defined twice (first on line " +
                std::to_string(lineOf(good, "colour 1 ")) + ")");
}

TEST(Garment, HeaderAndWholeFileProblemsAreRefused) {
  const std::string good = formatGarment(defaultGlove());
  EXPECT_EQ(errorOf(""), "glove.garment: empty file (no 'chromocap-garment 1')");
  EXPECT_EQ(errorOf("P6\n640 480\n"),
            "glove.garment:1: not a garment file (expected first line 'chromocap-garment 1')");
  EXPECT_EQ(errorOf("chromocap-garment 2\n" + good.substr(good.find('\n') + 1)),
            "glove.garment:1: format version 2 not supported (only 1)");
  EXPECT_EQ(errorOf(editLine(good, "patch 20 ", "")),
            "glove.garment: patch 20 (palm-ulnar-proximal) not assigned");
  EXPECT_EQ(errorOf(editLine(good, "colour 10 ", "")), "glove.garment: colour 10 not defined");
  EXPECT_EQ(errorOf(editLine(good, "name ", "")), "glove.garment: missing 'name'");
  // Patch 1 moved from red (1) to orange (2): red covers one patch, orange three.
  EXPECT_EQ(errorOf(editLine(good, "patch 1 ", "patch 1 thumb-tip 2")),
            "glove.garment: colour 1 (red) used by 1 patches; each colour must cover exactly two "
            "(§3.3)");
}

}  // namespace
}  // namespace chromocap
