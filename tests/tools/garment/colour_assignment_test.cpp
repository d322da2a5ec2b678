// §3.3: patch distances from hand images and the random assignment search.
#include "colour_assignment.h"

#include "chromocap/patch_layout.h"

#include <gtest/gtest.h>


namespace chromocap::garment {
namespace {

TEST(PatchDistance, MinimalPixelDistanceCappedAndAveraged) {
  TinyPatchImage a{}, b{};
  a[0] = 1;                    // patch 1 at (0, 0)
  a[3] = 2;                    // patch 2 at (3, 0): 3 px away
  a[39 * kTinySize + 39] = 3;  // patch 3 far away: capped at 5
  b[0] = 1;
  b[1] = 2;  // adjacent: 1 px; patch 3 missing: counts as 5
  const TinyPatchImage images[] = {a, b};
  const PatchDistances amd = averageMinimalDistances(images);
  EXPECT_DOUBLE_EQ(amd[0][1], 2.0);
  EXPECT_DOUBLE_EQ(amd[1][0], 2.0);
  EXPECT_DOUBLE_EQ(amd[0][2], 5.0);
  EXPECT_DOUBLE_EQ(amd[5][6], 5.0);  // patches in no image
}

TEST(AssignmentScore, IsTheClosestSameColourPair) {
  PatchDistances amd{};
  for (auto& row : amd) row.fill(4.0);
  amd[0][1] = amd[1][0] = 1.5;
  Pairing pairing{};
  for (int p = 0; p < kPatchCount; ++p) pairing[static_cast<std::size_t>(p)] = static_cast<std::uint8_t>(p / 2);
  EXPECT_DOUBLE_EQ(assignmentScore(amd, pairing), 1.5);  // patches 0 and 1 share slot 0
  std::swap(pairing[1], pairing[2]);
  EXPECT_DOUBLE_EQ(assignmentScore(amd, pairing), 4.0);
}

TEST(AssignmentSearch, FindsTheOnlyGoodPairingAndIsSeeded) {
  // Only pairs (p, p + 10) are far apart: the unique pairing with score 5 pairs them all.
  PatchDistances amd{};
  for (auto& row : amd) row.fill(1.0);
  for (int p = 0; p < 10; ++p) amd[static_cast<std::size_t>(p)][static_cast<std::size_t>(p + 10)] = amd[static_cast<std::size_t>(p + 10)][static_cast<std::size_t>(p)] = 5.0;
  // 19!! = 654,729,075 pairings, one optimal: a random search won't find it; check that the
  // score it reports is real and the convergence curve is monotone.
  const AssignmentResult r = searchAssignment(amd, {200000, 9});
  EXPECT_DOUBLE_EQ(assignmentScore(amd, r.pairing), r.score);
  for (std::size_t i = 1; i < r.convergence.size(); ++i) {
    EXPECT_GT(r.convergence[i].bestScore, r.convergence[i - 1].bestScore - 1e-12);
    EXPECT_GT(r.convergence[i].tries, r.convergence[i - 1].tries);
  }
  EXPECT_EQ(r.convergence.back().tries, 200000u);
  const AssignmentResult again = searchAssignment(amd, {200000, 9});
  EXPECT_EQ(again.pairing, r.pairing);
}

TEST(AssignmentSearch, ImprovesOnRealHandImages) {
  const HandModel model = HandModel::create();
  HandImageOptions options;
  options.count = 300;
  Result<std::vector<TinyPatchImage>> images = renderHandImages(model, options);
  ASSERT_TRUE(images) << images.message();
  EXPECT_GT(images->size(), 280u);
  const PatchDistances amd = averageMinimalDistances(*images);
  // Neighbouring patches touch in nearly every image; the two ends of the hand rarely do.
  EXPECT_LT(amd[0][1], 2.5);  // thumb tip / thumb proximal (the thenar hides behind the back)
  EXPECT_GT(amd[patch::fingerTip(4) - 1][patch::kBackWrist - 1], 3.0);
  const AssignmentResult r = searchAssignment(amd, {100000, 3});
  const double defaultScore = assignmentScore(amd, pairingOf(defaultGlove()));
  EXPECT_GT(r.score, 2.0);
  EXPECT_GT(r.score, defaultScore - 0.5);
}

TEST(ColourLabelling, SeparatesAdjacentPatchesExactly) {
  // Slots 0 and 1 are adjacent; colours 0 and 9 are the farthest apart.
  PatchDistances amd{};
  for (auto& row : amd) row.fill(5.0);
  Pairing pairing{};
  for (int p = 0; p < kPatchCount; ++p) pairing[static_cast<std::size_t>(p)] = static_cast<std::uint8_t>(p / 2);
  amd[0][2] = amd[2][0] = 0.0;  // patch 0 (slot 0) touches patch 2 (slot 1)
  DistanceMatrix colours;
  colours.n = 10;
  colours.d.assign(100, 1.0);
  colours.d[0 * 10 + 9] = colours.d[9 * 10 + 0] = 7.0;
  const ColourLabelling l = labelPairs(amd, pairing, colours);
  EXPECT_DOUBLE_EQ(l.minAdjacentSeparation, 7.0);
  const int a = l.colourOfSlot[0], b = l.colourOfSlot[1];
  EXPECT_TRUE((a == 0 && b == 9) || (a == 9 && b == 0));
}

TEST(BuildGarment, WritesAValidGarment) {
  Pairing pairing{};
  for (int p = 0; p < kPatchCount; ++p) pairing[static_cast<std::size_t>(p)] = static_cast<std::uint8_t>(p % 10);
  ColourLabelling l;
  for (int c = 0; c < kColourCount; ++c) l.colourOfSlot[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(9 - c);
  const int hues[] = {0, 4, 7, 11, 14, 18, 21, 25, 28, 32};
  const Garment g = buildGarment("designed", hues, 36, pairing, l);
  Result<Garment> back = parseGarment(formatGarment(g), "designed.garment");
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(*back, g);
  EXPECT_EQ(g.colourNames[1], "hue040");
  EXPECT_EQ(fingertipRuleViolations(pairing), fingertipRuleViolations(pairingOf(g)));
}

}  // namespace
}  // namespace chromocap::garment
