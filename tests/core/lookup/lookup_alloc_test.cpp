// The lookup runs on the per-frame path: after construction a search allocates nothing
// (house rule; scratch is owned by the object). Counts every operator new in this binary.
#include "../database/database_test_support.h"

#include "chromocap/lookup.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <cstdlib>


namespace chromocap {
namespace {

TEST(LookupAllocation, SearchAndBlendAllocateNothing) {
  DatabaseWriter w(testing::testMetadata());
  for (std::uint32_t i = 0; i < 50; ++i) ASSERT_TRUE(w.add(testing::syntheticEntry(i)).isOk());
  const auto db = testing::openBytes(testing::serialised(w));
  ASSERT_TRUE(db.view.isOk());
  BruteForceLookup lookup(*db.view);
  const TinyImage query = testing::syntheticEntry(77).tiny;
  std::array<Neighbour, kBlendNeighbours> out{};

  const long before = testing::allocationCount();
  const std::size_t n = lookup.search(query, out);
  const BlendedEstimate e = blendNeighbours(*db.view, std::span<const Neighbour>(out).first(n));
  const long after = testing::allocationCount();

  EXPECT_EQ(n, kBlendNeighbours);
  EXPECT_TRUE(e.pose.allFinite());
  EXPECT_EQ(after - before, 0) << "allocations during search + blend";
}

}  // namespace
}  // namespace chromocap
