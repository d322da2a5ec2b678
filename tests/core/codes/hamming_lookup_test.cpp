// §4.2 Hamming lookup on a synthetic database with fixed codes: the re-rank is exact on its
// candidates, equals brute force when it re-ranks everything, refuses a database without codes,
// and allocates nothing per query.
#include "codes_test_support.h"

#include "chromocap/hamming_lookup.h"
#include "chromocap/lookup.h"
#include "chromocap/tiny_distance.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <algorithm>
#include <cstdlib>


namespace chromocap {
namespace {

constexpr std::uint32_t kEntries = 150;

// Queries near, but not equal to, database entries: an entry with a few pixels moved.
TinyImage query(std::uint32_t q) {
  TinyImage t = testing::syntheticEntry(q % kEntries).tiny;
  std::uint64_t state = q;
  for (int k = 0; k < 40; ++k) {
    const auto p = static_cast<std::size_t>(testing::splitMix(state) % kTinyPixels);
    t.ids[p] = static_cast<std::uint8_t>(testing::splitMix(state) % (kColourCount + 1));
  }
  return t;
}

class HammingLookupTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = testing::openBytes(testing::syntheticDatabase(kEntries, 128));
    ASSERT_TRUE(db_.view.isOk()) << db_.view.message();
  }
  std::vector<Neighbour> exact(const TinyImage& q, std::span<const HammingCandidate> candidates) const {
    auto qf = std::make_unique<TinyDistanceField>(), ef = std::make_unique<TinyDistanceField>();
    computeDistanceField(q, *qf);
    std::vector<Neighbour> all;
    TinyImage e;
    for (const HammingCandidate& c : candidates) {
      db_.view->tinyImage(c.index, e);
      computeDistanceField(e, *ef);
      all.push_back({c.index, tinyDistance(q, *qf, e, *ef)});
    }
    std::sort(all.begin(), all.end(), [](const Neighbour& a, const Neighbour& b) {
      return a.distance != b.distance ? a.distance < b.distance : a.index < b.index;
    });
    return all;
  }
  testing::OpenedDatabase db_;
};

TEST_F(HammingLookupTest, RerankIsExactOnTheCandidates) {
  auto lookup = HammingLookup::create(*db_.view, 40);
  ASSERT_TRUE(lookup.isOk()) << lookup.message();
  for (std::uint32_t q = 0; q < 30; ++q) {
    const TinyImage t = query(q * 7);
    std::array<Neighbour, kBlendNeighbours> out{};
    const std::size_t k = (*lookup)->search(t, out);
    ASSERT_EQ((*lookup)->candidates().size(), 40u);
    const auto expected = exact(t, (*lookup)->candidates());
    ASSERT_EQ(k, kBlendNeighbours);
    for (std::size_t i = 0; i < k; ++i) EXPECT_EQ(out[i], expected[i]) << "query " << q << " rank " << i;
  }
}

TEST_F(HammingLookupTest, RerankingEveryEntryEqualsBruteForce) {
  auto lookup = HammingLookup::create(*db_.view, kEntries);
  ASSERT_TRUE(lookup.isOk()) << lookup.message();
  BruteForceLookup brute(*db_.view);
  for (std::size_t k : {std::size_t{1}, std::size_t{10}, kMaxNeighbours}) {
    for (std::uint32_t q = 0; q < 10; ++q) {
      const TinyImage t = query(q * 13 + k);
      std::array<Neighbour, kMaxNeighbours> a{}, b{};
      const std::size_t na = (*lookup)->search(t, std::span<Neighbour>(a.data(), k));
      const std::size_t nb = brute.search(t, std::span<Neighbour>(b.data(), k));
      ASSERT_EQ(na, nb);
      for (std::size_t i = 0; i < na; ++i) EXPECT_EQ(a[i], b[i]) << "k " << k << " query " << q;
    }
  }
}

// The tracker's trials ask "is any entry nearer than d?" (Pipeline::nearestBelow). A bound
// must give the unbounded answer with the entries at or beyond it dropped: bounds between,
// at and around the true distances, for k = 1 and k = 10.
TEST_F(HammingLookupTest, ABoundDropsExactlyTheNeighboursAtOrBeyondIt) {
  auto lookup = HammingLookup::create(*db_.view, 60);
  ASSERT_TRUE(lookup.isOk()) << lookup.message();
  int boundedSomething = 0;
  for (std::size_t k : {std::size_t{1}, kBlendNeighbours}) {
    for (std::uint32_t q = 0; q < 20; ++q) {
      const TinyImage t = query(q * 11 + 3);
      std::array<Neighbour, kMaxNeighbours> all{};
      const std::size_t n = (*lookup)->search(t, std::span<Neighbour>(all.data(), k));
      ASSERT_EQ(n, k);
      const std::uint32_t first = all[0].distance, last = all[n - 1].distance;
      for (std::uint32_t below : {0u, first, first + 1, (first + last) / 2, last, last + 1, kNoDistanceBound}) {
        std::array<Neighbour, kMaxNeighbours> bounded{};
        const std::size_t m = (*lookup)->search(t, std::span<Neighbour>(bounded.data(), k), below);
        std::size_t expected = 0;
        while (expected < n && all[expected].distance < below) ++expected;
        ASSERT_EQ(m, expected) << "k " << k << " query " << q << " below " << below;
        for (std::size_t i = 0; i < m; ++i) EXPECT_EQ(bounded[i], all[i]) << "k " << k << " query " << q;
        boundedSomething += m < n;
      }
    }
  }
  EXPECT_GT(boundedSomething, 0);
}

TEST_F(HammingLookupTest, ExactEntryIsFoundAtDistanceZero) {
  auto lookup = HammingLookup::create(*db_.view);
  ASSERT_TRUE(lookup.isOk());
  EXPECT_EQ((*lookup)->rerank(), kDefaultRerank);
  for (std::uint32_t i : {3u, 77u, 149u}) {
    std::array<Neighbour, 1> out{};
    ASSERT_EQ((*lookup)->search(testing::syntheticEntry(i).tiny, out), 1u);
    EXPECT_EQ(out[0].distance, 0u);
  }
}

TEST(HammingLookupRefusal, DatabaseWithoutCodes) {
  const auto db = testing::openBytes(testing::syntheticDatabase(10, 0));
  ASSERT_TRUE(db.view.isOk());
  auto lookup = HammingLookup::create(*db.view);
  ASSERT_FALSE(lookup.isOk());
  EXPECT_NE(lookup.message().find("db.chromodb"), std::string::npos) << lookup.message();
  EXPECT_NE(lookup.message().find("no §4.2 codes"), std::string::npos) << lookup.message();
  EXPECT_NE(lookup.message().find("--code-bits"), std::string::npos) << lookup.message();
}

TEST_F(HammingLookupTest, RefusesRerankOutOfRange) {
  EXPECT_FALSE(HammingLookup::create(*db_.view, 0).isOk());
  EXPECT_FALSE(HammingLookup::create(*db_.view, kHammingMaxK + 1).isOk());
}

TEST_F(HammingLookupTest, SearchAllocatesNothing) {
  auto lookup = HammingLookup::create(*db_.view, 100);
  ASSERT_TRUE(lookup.isOk());
  const TinyImage t = query(5);
  std::array<Neighbour, kBlendNeighbours> out{};
  (*lookup)->search(t, out);
  const long before = testing::allocationCount();
  for (int i = 0; i < 5; ++i) (*lookup)->search(t, out);
  EXPECT_EQ(testing::allocationCount(), before);
}

}  // namespace
}  // namespace chromocap
