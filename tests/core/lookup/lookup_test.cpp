// §4.1.3 brute-force nearest neighbours and the §4.1.4 blend, on a small synthetic database.
#include "../database/database_test_support.h"

#include "chromocap/lookup.h"
#include "chromocap/pose_math.h"
#include "chromocap/tiny_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace chromocap {
namespace {

using testing::openBytes;
using testing::serialised;
using testing::syntheticEntry;

constexpr std::uint32_t kEntries = 120;

class LookupTest : public ::testing::Test {
 protected:
  void SetUp() override {
    DatabaseWriter w(testing::testMetadata());
    for (std::uint32_t i = 0; i < kEntries; ++i) {
      // Entries 40, 70 and 100 repeat entry 10's image: exact ties.
      const std::uint32_t source = (i == 40 || i == 70 || i == 100) ? 10 : i;
      DatabaseEntry e = syntheticEntry(i);
      e.tiny = syntheticEntry(source).tiny;
      ASSERT_TRUE(w.add(e).isOk());
    }
    db_ = openBytes(serialised(w));
    ASSERT_TRUE(db_.view.isOk()) << db_.view.message();
  }

  const DatabaseView& view() const { return *db_.view; }

  TinyImage tiny(std::size_t i) const {
    TinyImage t;
    view().tinyImage(i, t);
    return t;
  }

  // Every entry's distance, sorted by (distance, index): what the lookup must return.
  std::vector<Neighbour> fullScan(const TinyImage& query) const {
    auto qf = std::make_unique<TinyDistanceField>();
    auto ef = std::make_unique<TinyDistanceField>();
    computeDistanceField(query, *qf);
    std::vector<Neighbour> all;
    for (std::uint32_t i = 0; i < view().size(); ++i) {
      const TinyImage e = tiny(i);
      computeDistanceField(e, *ef);
      all.push_back({i, tinyDistance(query, *qf, e, *ef)});
    }
    std::sort(all.begin(), all.end(), [](const Neighbour& a, const Neighbour& b) {
      return a.distance != b.distance ? a.distance < b.distance : a.index < b.index;
    });
    return all;
  }

  testing::OpenedDatabase db_;
};

TEST_F(LookupTest, AQueryEqualToAnEntryFindsItAtDistanceZero) {
  BruteForceLookup lookup(view());
  std::array<Neighbour, kBlendNeighbours> out{};
  for (std::uint32_t i : {0u, 7u, 59u, 119u}) {
    ASSERT_EQ(lookup.search(tiny(i), out), kBlendNeighbours);
    EXPECT_EQ(out[0], (Neighbour{i, 0})) << i;
    for (std::size_t k = 1; k < out.size(); ++k) EXPECT_LE(out[k - 1].distance, out[k].distance);
  }
}

TEST_F(LookupTest, EqualsTheFullScanIncludingTieOrder) {
  BruteForceLookup lookup(view());
  std::array<Neighbour, kMaxNeighbours> out{};
  std::size_t fields = 0;
  for (std::uint32_t q : {3u, 10u, 64u}) {
    // A perturbed query so the distances are not trivially 0: shift the image by one pixel.
    TinyImage query{};
    const TinyImage base = tiny(q);
    for (int y = 0; y < kTinySize; ++y)
      for (int x = 1; x < kTinySize; ++x) query.at(x, y) = base.at(x - 1, y);
    const std::vector<Neighbour> want = fullScan(query);
    ASSERT_EQ(lookup.search(query, out), kMaxNeighbours);
    for (std::size_t k = 0; k < out.size(); ++k) EXPECT_EQ(out[k], want[k]) << "query " << q << " rank " << k;
    std::array<Neighbour, 3> few{};
    ASSERT_EQ(lookup.search(query, few), 3u);
    for (std::size_t k = 0; k < few.size(); ++k) EXPECT_EQ(few[k], want[k]) << "query " << q << " rank " << k;
    fields += lookup.fieldsComputed();
  }
  EXPECT_LT(fields, 3 * view().size());  // the d(e -> q) lower bound skipped some entries' fields
}

TEST_F(LookupTest, ExactTiesComeOutByIndex) {
  BruteForceLookup lookup(view());
  std::array<Neighbour, 5> out{};
  ASSERT_EQ(lookup.search(tiny(70), out), 5u);
  EXPECT_EQ(out[0], (Neighbour{10, 0}));
  EXPECT_EQ(out[1], (Neighbour{40, 0}));
  EXPECT_EQ(out[2], (Neighbour{70, 0}));
  EXPECT_EQ(out[3], (Neighbour{100, 0}));
  EXPECT_GT(out[4].distance, 0u);
}

TEST_F(LookupTest, AskingForMoreThanThereIsReturnsWhatThereIs) {
  BruteForceLookup lookup(view());
  std::vector<Neighbour> out(kMaxNeighbours + 8);
  EXPECT_EQ(lookup.search(tiny(1), out), kMaxNeighbours);
  EXPECT_EQ(lookup.search(tiny(1), std::span<Neighbour>()), 0u);
}

TEST(BruteForceLookup, ASmallDatabaseReturnsAllEntries) {
  DatabaseWriter w(testing::testMetadata());
  for (std::uint32_t i = 0; i < 3; ++i) ASSERT_TRUE(w.add(syntheticEntry(i)).isOk());
  const auto db = openBytes(serialised(w));
  ASSERT_TRUE(db.view.isOk());
  BruteForceLookup lookup(*db.view);
  std::array<Neighbour, 10> out{};
  EXPECT_EQ(lookup.search(syntheticEntry(2).tiny, out), 3u);
  EXPECT_EQ(out[0], (Neighbour{2, 0}));
}

TEST(BlendWeights, FollowEquation41) {
  // d = 1, 2, 3 px; sigma = mean = 2 px; w ~ exp(-1/4), exp(-1), exp(-9/4).
  const std::array<Neighbour, 3> n = {{{5, 256}, {9, 512}, {2, 768}}};
  std::array<float, 3> w{};
  blendWeights(n, w);
  const double a = std::exp(-0.25), b = std::exp(-1.0), c = std::exp(-2.25), sum = a + b + c;
  EXPECT_NEAR(w[0], a / sum, 1e-6);
  EXPECT_NEAR(w[1], b / sum, 1e-6);
  EXPECT_NEAR(w[2], c / sum, 1e-6);
  EXPECT_NEAR(w[0], 0.622006, 1e-5);  // by hand: 0.778801 / (0.778801 + 0.367879 + 0.105399)
}

TEST(BlendWeights, ExactMatchesShareTheWeightWhenSigmaIsZero) {
  const std::array<Neighbour, 4> n = {{{1, 0}, {2, 0}, {3, 0}, {4, 0}}};
  std::array<float, 4> w{};
  blendWeights(n, w);
  for (float x : w) EXPECT_FLOAT_EQ(x, 0.25f);
  const std::array<Neighbour, 1> one = {{{8, 0}}};
  std::array<float, 1> w1{};
  blendWeights(one, w1);
  EXPECT_FLOAT_EQ(w1[0], 1.f);
}

TEST(BlendWeights, NearerNeighboursWeighMoreAndTheWeightsSumToOne) {
  std::array<Neighbour, kBlendNeighbours> n{};
  for (std::uint32_t k = 0; k < n.size(); ++k) n[k] = {k, 100 + 97 * k};
  std::array<float, kBlendNeighbours> w{};
  blendWeights(n, w);
  float sum = 0.f;
  for (std::size_t k = 0; k < w.size(); ++k) {
    sum += w[k];
    if (k > 0) {
      EXPECT_LT(w[k], w[k - 1]);
    }
  }
  EXPECT_NEAR(sum, 1.f, 1e-6f);
}

TEST_F(LookupTest, BlendingOneNeighbourReturnsItsPoseAndGeometry) {
  const std::array<Neighbour, 1> n = {{{17, 900}}};
  const BlendedEstimate e = blendNeighbours(view(), n);
  const HandPose want = view().pose(17);
  EXPECT_EQ(e.pose.head<3>(), Vec3f::Zero());
  // Within float rounding (armv7 NEON divides by reciprocal estimate, ~4e-6 relative), far
  // below the 1e-4 rad storage step.
  for (int k = dof::kFirstFinger; k < kDofCount; ++k) EXPECT_NEAR(e.pose[k], want[k], 1e-5f);
  EXPECT_LT(poseRotation(e.pose).angularDistance(poseRotation(want)), 1e-4f);
  const EntryGeometry g = view().geometry(17);
  EXPECT_NEAR((e.geometry.wristTiny - g.wristTiny).norm(), 0.f, 1e-5f);
  EXPECT_NEAR(e.geometry.cropHalfSize, g.cropHalfSize, 1e-5f);
  EXPECT_NEAR(e.geometry.wristDepthOffsetMm, g.wristDepthOffsetMm, 1e-5f);
}

TEST_F(LookupTest, BlendingTwoNeighboursAveragesWithTheEquation41Weights) {
  const std::array<Neighbour, 2> n = {{{3, 256}, {4, 768}}};  // sigma 2 px: exp(-1/4) : exp(-9/4)
  const double a = std::exp(-0.25), b = std::exp(-2.25);
  const float wa = static_cast<float>(a / (a + b)), wb = static_cast<float>(b / (a + b));
  const BlendedEstimate e = blendNeighbours(view(), n);
  const HandPose p3 = view().pose(3), p4 = view().pose(4);
  for (int k = dof::kFirstFinger; k < kDofCount; ++k) EXPECT_NEAR(e.pose[k], wa * p3[k] + wb * p4[k], 1e-5f);
  const float crop = wa * view().geometry(3).cropHalfSize + wb * view().geometry(4).cropHalfSize;
  EXPECT_NEAR(e.geometry.cropHalfSize, crop, 1e-4f);
  // The blended rotation lies between the two, nearer the heavier one.
  const auto r3 = poseRotation(p3), r4 = poseRotation(p4), r = poseRotation(e.pose);
  EXPECT_LT(r.angularDistance(r3), r.angularDistance(r4));
  EXPECT_LE(r.angularDistance(r3) + r.angularDistance(r4), r3.angularDistance(r4) + 1e-3f);
}

TEST_F(LookupTest, BlendingNothingGivesTheZeroEstimate) {
  const BlendedEstimate e = blendNeighbours(view(), {});
  EXPECT_EQ(e.pose, HandPose::Zero());
  EXPECT_EQ(e.geometry.cropHalfSize, 0.f);
}

TEST(NeighbourSelector, KeepsTheKBestUnderDistanceThenIndex) {
  NeighbourSelector s;
  s.reset(3);
  const std::array<Neighbour, 7> offers = {{{0, 50}, {1, 10}, {2, 50}, {3, 5}, {4, 10}, {5, 10}, {6, 4}}};
  for (const Neighbour& n : offers) s.offer(n.index, n.distance);
  std::array<Neighbour, 3> out{};
  ASSERT_EQ(s.sorted(out), 3u);
  EXPECT_EQ(out[0], (Neighbour{6, 4}));
  EXPECT_EQ(out[1], (Neighbour{3, 5}));
  EXPECT_EQ(out[2], (Neighbour{1, 10}));
  EXPECT_FALSE(s.accepts(7, 10));  // equal distance, higher index: not better than {1, 10}
  EXPECT_TRUE(s.accepts(0, 10));
}

}  // namespace
}  // namespace chromocap
