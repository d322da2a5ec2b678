// hammingTopK must not touch the heap: it runs once per frame on the tracker's hot path. This
// binary replaces the global operator new to count allocations around the calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "chromocap/hamming.h"
#include "hamming_test_data.h"

namespace {
std::atomic<long> gAllocations{0};
}  // namespace

void* operator new(std::size_t size) {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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

  const long before = gAllocations.load();
  for (std::size_t q = 0; q < 8; ++q) {
    EXPECT_EQ(hammingTopK(codes.data(), n, 3, &queries[3 * q], 300, out.data()), 300u);
    for (HammingKernel k : kernels) {
      EXPECT_EQ(hammingTopKWith(k, codes.data(), n, 3, &queries[3 * q], 1024, out.data()), 1024u);
      EXPECT_EQ(hammingDistances(k, codes.data(), n, 3, &queries[3 * q], distances.data()), n);
    }
  }
  EXPECT_EQ(gAllocations.load() - before, 0);
}

}  // namespace
}  // namespace chromocap
