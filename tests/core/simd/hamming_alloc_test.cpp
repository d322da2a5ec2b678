// hammingTopK must not touch the heap: it runs once per frame on the tracker's hot path. This
// binary replaces the global operator new to count allocations around the calls.
#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <cstdlib>

#include "chromocap/hamming.h"
#include "hamming_test_data.h"


namespace chromocap {
namespace {

TEST(HammingTopKAllocation, NoHeapAllocationPerQuery) {
  const std::size_t n = 10007;
  const auto codes = test::randomCodes(n, 3, 1);
  const auto queries = test::randomCodes(8, 3, 2);
  const auto kernels = availableHammingKernels();
  std::vector<HammingCandidate> out(kHammingMaxK);
  std::vector<std::uint16_t> distances(n);
  (void)activeHammingKernel();  // the one-time choice is made outside the measured window

  const long before = testing::allocationCount();
  for (std::size_t q = 0; q < 8; ++q) {
    EXPECT_EQ(hammingTopK(codes.data(), n, 3, &queries[3 * q], 300, out.data()), 300u);
    for (HammingKernel k : kernels) {
      EXPECT_EQ(hammingTopKWith(k, codes.data(), n, 3, &queries[3 * q], 1024, out.data()), 1024u);
      EXPECT_EQ(hammingDistances(k, codes.data(), n, 3, &queries[3 * q], distances.data()), n);
    }
  }
  EXPECT_EQ(testing::allocationCount() - before, 0);
}

}  // namespace
}  // namespace chromocap
