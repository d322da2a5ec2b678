// The second glove (tools/garment/twin_garment.h): the twin's ten colours, told apart from the
// twin at every patch, and the shipped right glove is such a garment.
#include "twin_garment.h"

#include "chromocap/garment.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace chromocap::garment {
namespace {

// A 10 x 10 distance matrix: colours i and j are |i - j| sigma apart, 0 on the diagonal.
DistanceMatrix lineDistances() {
  DistanceMatrix d{kColourCount, {}};
  for (int i = 0; i < kColourCount; ++i)
    for (int j = 0; j < kColourCount; ++j) d.d.push_back(std::abs(i - j));
  return d;
}

PatchDistances far() {
  PatchDistances amd{};
  for (auto& row : amd) row.fill(kSigmaMax);
  return amd;
}

TEST(TwinGarment, NoPatchKeepsTheTwinsColourEvenWithTheTwinsOwnPairs) {
  const Garment& twin = defaultGlove();
  const Pairing pairing = pairingOf(twin);  // the hardest case: the same pairs
  const TwinLabelling l = labelTwinPairs(far(), pairing, lineDistances(), twin);
  EXPECT_EQ(l.sharedPatches, 0);
  EXPECT_GT(l.minTwinSeparation, 0.0);
  const Garment g = buildTwinGarment("twin", twin, pairing, l);
  EXPECT_EQ(g.albedo, twin.albedo);
  EXPECT_EQ(g.colourNames, twin.colourNames);
  for (int p = 0; p < kPatchCount; ++p) EXPECT_NE(g.patchColour[static_cast<std::size_t>(p)], twin.patchColour[static_cast<std::size_t>(p)]) << p;
  EXPECT_TRUE(parseGarment(formatGarment(g), "twin"));  // every colour still on exactly two patches
}

TEST(TwinGarment, AdjacencyStillCountsAfterTheTwinCriterion) {
  const Garment& twin = defaultGlove();
  const Pairing pairing = pairingOf(twin);
  const TwinLabelling free = labelTwinPairs(far(), pairing, lineDistances(), twin);
  PatchDistances amd = far();
  amd[0][1] = amd[1][0] = 1.0;  // thumb tip and thumb proximal touch
  const TwinLabelling l = labelTwinPairs(amd, pairing, lineDistances(), twin);
  EXPECT_EQ(l.sharedPatches, 0);
  EXPECT_EQ(l.minTwinSeparation, free.minTwinSeparation);  // criterion 1 first
  const auto colourOf = [&](const TwinLabelling& x, int patch) {
    return x.colourOfSlot[pairing[static_cast<std::size_t>(patch)]];
  };
  // Criterion 2 among the maps criterion 1 keeps: the touching pair is at least as far apart
  // as in the map chosen without it.
  EXPECT_GE(std::abs(colourOf(l, 0) - colourOf(l, 1)), std::abs(colourOf(free, 0) - colourOf(free, 1)));
  EXPECT_EQ(l.minAdjacentSeparation, std::abs(colourOf(l, 0) - colourOf(l, 1)));
}

TEST(TwinGarment, ChartHuesOfTheDefaultGlove) {
  auto hues = chartHuesOf(defaultGlove());
  ASSERT_TRUE(hues) << hues.message();
  const std::array<int, kColourCount> want{0, 3, 6, 10, 14, 18, 21, 24, 28, 32};  // 0, 30, .. 320 degrees
  EXPECT_EQ(*hues, want);
  Garment grey = defaultGlove();
  grey.albedo[4] = {120, 120, 120};
  auto bad = chartHuesOf(grey);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("colour 5"), std::string::npos) << bad.message();
}

TEST(TwinGarment, TheShippedRightGloveDiffersFromTheLeftAtEveryPatch) {
  const char* src = std::getenv("CHROMOCAP_SOURCE_DIR");
  const std::string path = std::string(src ? src : ".") + "/deploy/garments/glove20-right.garment";
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path;
  std::stringstream text;
  text << in.rdbuf();
  auto right = parseGarment(text.str(), path);
  ASSERT_TRUE(right) << right.message();
  const Garment& left = defaultGlove();
  EXPECT_EQ(right->albedo, left.albedo);  // one colour model for both gloves
  for (int p = 0; p < kPatchCount; ++p)
    EXPECT_NE(right->patchColour[static_cast<std::size_t>(p)], left.patchColour[static_cast<std::size_t>(p)]) << "patch " << p + 1;
}

}  // namespace
}  // namespace chromocap::garment
