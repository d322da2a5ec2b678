// Every Hamming distance kernel against a bit-by-bit reference: exact, for every code length,
// for every n around the vector widths (tails), on whatever architecture the test runs on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>

#include "chromocap/hamming.h"
#include "hamming_test_data.h"

namespace chromocap {
namespace {

using test::bitwiseDistance;
using test::randomCodes;

bool isAvailable(HammingKernel k) {
  const auto all = availableHammingKernels();
  return std::find(all.begin(), all.end(), k) != all.end();
}

TEST(HammingKernels, ScalarIsAlwaysAvailableAndActiveIsAvailable) {
  const auto all = availableHammingKernels();
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front(), HammingKernel::Scalar);
  EXPECT_TRUE(isAvailable(activeHammingKernel()));
  std::set<std::string> names;
  for (HammingKernel k : {HammingKernel::Scalar, HammingKernel::Sse42, HammingKernel::Avx2,
                          HammingKernel::Avx512Vpopcnt, HammingKernel::Neon}) {
    names.insert(kernelName(k));
  }
  EXPECT_EQ(names.size(), 5u);
  std::printf("active Hamming kernel: %s; available:", kernelName(activeHammingKernel()));
  for (HammingKernel k : all) std::printf(" %s", kernelName(k));
  std::printf("\n");
}

// The kernel a platform is meant to test must really be compiled in: a NEON build that silently
// fell back to scalar would make the cross-architecture check meaningless.
TEST(HammingKernels, PlatformKernelIsCompiledIn) {
#if defined(__ARM_NEON)
  EXPECT_TRUE(isAvailable(HammingKernel::Neon));
  EXPECT_EQ(activeHammingKernel(), HammingKernel::Neon);
#elif defined(__x86_64__)
  __builtin_cpu_init();
  EXPECT_EQ(isAvailable(HammingKernel::Sse42), __builtin_cpu_supports("popcnt") != 0);
  EXPECT_EQ(isAvailable(HammingKernel::Avx2), __builtin_cpu_supports("avx2") != 0);
  const bool vpopcnt = __builtin_cpu_supports("avx512vpopcntdq") &&
                       __builtin_cpu_supports("avx512bw");
  EXPECT_EQ(isAvailable(HammingKernel::Avx512Vpopcnt), vpopcnt);
  if (vpopcnt) {
    EXPECT_EQ(activeHammingKernel(), HammingKernel::Avx512Vpopcnt);
  }
#else
  GTEST_SKIP() << "no SIMD kernel for this architecture";
#endif
}

TEST(HammingKernels, EveryKernelMatchesBitwiseReference) {
  const std::size_t sizes[] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 33, 63, 64, 65, 100, 1031};
  for (HammingKernel kernel : availableHammingKernels()) {
    for (std::size_t words = 1; words <= kHammingMaxWords; ++words) {
      for (std::size_t n : sizes) {
        const auto codes = randomCodes(n, words, 1000 * words + n);
        const auto query = randomCodes(1, words, 7 + words);
        std::vector<std::uint16_t> got(n + 1, 0xBEEF);
        ASSERT_EQ(hammingDistances(kernel, codes.data(), n, words, query.data(), got.data()), n);
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_EQ(got[i], bitwiseDistance(&codes[i * words], query.data(), words))
              << kernelName(kernel) << " words=" << words << " n=" << n << " i=" << i;
        }
        EXPECT_EQ(got[n], 0xBEEF) << kernelName(kernel) << " wrote past n=" << n;
      }
    }
  }
}

// Sparse differences place single set bits in every word and bit position, so a kernel that
// mixes up which word belongs to which code (the lane bookkeeping of the wide kernels) fails.
TEST(HammingKernels, SingleBitDifferencesLandOnTheRightCode) {
  for (HammingKernel kernel : availableHammingKernels()) {
    for (std::size_t words = 1; words <= kHammingMaxWords; ++words) {
      const std::size_t n = 64 * words + 3;
      const auto query = randomCodes(1, words, 99);
      std::vector<std::uint64_t> codes(n * words);
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t w = 0; w < words; ++w) codes[i * words + w] = query[w];
        const std::size_t bit = i % (64 * words);
        codes[i * words + bit / 64] ^= 1ull << (bit % 64);
        if (i % 3 == 0) codes[i * words + (bit / 64 + 1) % words] ^= 1ull << ((bit * 7) % 64);
      }
      std::vector<std::uint16_t> got(n);
      ASSERT_EQ(hammingDistances(kernel, codes.data(), n, words, query.data(), got.data()), n);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(got[i], bitwiseDistance(&codes[i * words], query.data(), words))
            << kernelName(kernel) << " words=" << words << " i=" << i;
      }
    }
  }
}

TEST(HammingKernels, MaximumDistanceDoesNotOverflow) {
  for (HammingKernel kernel : availableHammingKernels()) {
    for (std::size_t words = 1; words <= kHammingMaxWords; ++words) {
      const std::size_t n = 19;
      const std::vector<std::uint64_t> codes(n * words, ~0ull);
      const std::vector<std::uint64_t> query(words, 0);
      std::vector<std::uint16_t> got(n);
      ASSERT_EQ(hammingDistances(kernel, codes.data(), n, words, query.data(), got.data()), n);
      for (std::uint16_t d : got) ASSERT_EQ(d, 64 * words) << kernelName(kernel);
    }
  }
}

TEST(HammingKernels, RefusesBadArgumentsAndMissingKernels) {
  const auto codes = randomCodes(4, 9, 1);
  std::uint16_t out[4] = {1, 2, 3, 4};
  EXPECT_EQ(hammingDistances(HammingKernel::Scalar, codes.data(), 4, 0, codes.data(), out), 0u);
  EXPECT_EQ(hammingDistances(HammingKernel::Scalar, codes.data(), 4, 9, codes.data(), out), 0u);
  for (HammingKernel k : {HammingKernel::Sse42, HammingKernel::Avx2, HammingKernel::Avx512Vpopcnt,
                          HammingKernel::Neon}) {
    if (isAvailable(k)) continue;
    EXPECT_EQ(hammingDistances(k, codes.data(), 4, 3, codes.data(), out), 0u) << kernelName(k);
    HammingCandidate c[4];
    EXPECT_EQ(hammingTopKWith(k, codes.data(), 4, 3, codes.data(), 2, c), 0u) << kernelName(k);
  }
  EXPECT_EQ(out[0], 1);
  EXPECT_EQ(out[3], 4);
}

}  // namespace
}  // namespace chromocap
