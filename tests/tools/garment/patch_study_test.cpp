// Figure 3-5 on our data: merged gloves and the retrieval study on a small database.
#include "patch_study.h"

#include <gtest/gtest.h>

#include <set>

namespace chromocap::garment {
namespace {

TEST(MergedGloves, HaveTheAdvertisedNumberOfPatches) {
  for (int n : studyPatchCounts()) {
    Result<std::array<std::uint8_t, kPatchCount>> c = mergedPatchColours(n, defaultGlove());
    ASSERT_TRUE(c) << n;
    const std::set<int> distinct(c->begin(), c->end());
    EXPECT_EQ(static_cast<int>(distinct.size()), n == 20 ? kColourCount : n) << n;
    EXPECT_EQ(*distinct.begin(), 1);
  }
  Result<std::array<std::uint8_t, kPatchCount>> bad = mergedPatchColours(4, defaultGlove());
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.message(), "no merged glove of 4 patches (1, 2, 3, 5, 7, 9 or 20)");
}

TEST(PatchStudy, MorePatchesRetrieveBetterThanTheSilhouette) {
  PatchStudyOptions o;
  o.databaseSize = 250;
  o.queries = 40;
  o.patchCounts = {1, 20};
  Result<std::vector<PatchStudyPoint>> points = runPatchStudy(HandModel::create(), defaultGlove(), o);
  ASSERT_TRUE(points) << points.message();
  ASSERT_EQ(points->size(), 2u);
  EXPECT_EQ((*points)[0].colours, 1);
  EXPECT_EQ((*points)[1].colours, 10);
  // A uniformly coloured glove confuses palm and back, left and right: much larger errors.
  EXPECT_GT((*points)[0].meanErrorMm, 1.3 * (*points)[1].meanErrorMm);
  EXPECT_GT((*points)[1].meanErrorMm, 1.0);  // a small database does not hold every query
}

}  // namespace
}  // namespace chromocap::garment
