// hammingTopK against a brute-force sort, for every kernel: random data, heavy ties, orders that
// make every code a candidate (the selection's worst case), k around and above n and the cap.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>

#include "chromocap/hamming.h"
#include "hamming_test_data.h"

namespace chromocap {
namespace {

using test::bitwiseDistance;
using test::randomCodes;

struct Case {
  std::string name;
  std::vector<std::uint64_t> codes;
  std::vector<std::uint64_t> query;
  std::size_t words;
  std::size_t n() const { return codes.size() / words; }
};

// Sort every (distance, index) pair and keep the first min(k, n, kHammingMaxK).
std::vector<std::pair<std::uint32_t, std::uint32_t>> bruteForce(const Case& c, std::size_t k) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> all;
  for (std::size_t i = 0; i < c.n(); ++i) {
    all.emplace_back(bitwiseDistance(&c.codes[i * c.words], c.query.data(), c.words),
                     static_cast<std::uint32_t>(i));
  }
  std::sort(all.begin(), all.end());
  all.resize(std::min({k, c.n(), kHammingMaxK}));
  return all;
}

void expectTopKMatches(const Case& c, std::size_t k) {
  const auto expected = bruteForce(c, k);
  for (HammingKernel kernel : availableHammingKernels()) {
    std::vector<HammingCandidate> out(k + 1, HammingCandidate{0xFFFFFFFFu, 0xFFFFFFFFu});
    const std::size_t got = hammingTopKWith(kernel, c.codes.data(), c.n(), c.words,
                                            c.query.data(), k, out.data());
    ASSERT_EQ(got, expected.size()) << c.name << " k=" << k << " " << kernelName(kernel);
    for (std::size_t i = 0; i < got; ++i) {
      ASSERT_EQ(out[i].distance, expected[i].first)
          << c.name << " k=" << k << " rank " << i << " " << kernelName(kernel);
      ASSERT_EQ(out[i].index, expected[i].second)
          << c.name << " k=" << k << " rank " << i << " " << kernelName(kernel);
    }
    EXPECT_EQ(out[got].index, 0xFFFFFFFFu) << c.name << " wrote past the result";
  }
}

Case randomCase(std::size_t n, std::size_t words, std::uint64_t seed) {
  return {"random n=" + std::to_string(n) + " words=" + std::to_string(words),
          randomCodes(n, words, seed), randomCodes(1, words, seed + 1), words};
}

// Codes drawn from a pool of a few distinct codes: thousands of exact ties.
Case tiesCase(std::size_t n, std::size_t words, std::size_t pool, std::uint64_t seed) {
  const auto distinct = randomCodes(pool, words, seed);
  std::mt19937_64 rng(seed + 2);
  Case c{"ties n=" + std::to_string(n) + " pool=" + std::to_string(pool), {}, distinct, words};
  c.query.resize(words);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = rng() % pool;
    c.codes.insert(c.codes.end(), distinct.begin() + static_cast<std::ptrdiff_t>(p * words),
                   distinct.begin() + static_cast<std::ptrdiff_t>((p + 1) * words));
  }
  return c;
}

// Code i differs from the query in a number of bits that falls (or rises) with i, so with
// falling distances every code beats the current k-th best: every code becomes a candidate.
Case monotoneCase(std::size_t n, std::size_t words, bool falling) {
  Case c{std::string(falling ? "falling" : "rising") + " n=" + std::to_string(n), {},
         randomCodes(1, words, 5), words};
  const std::size_t bits = 64 * words;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t step = falling ? n - 1 - i : i;
    const std::size_t flips = step * bits / n;
    for (std::size_t w = 0; w < words; ++w) {
      const std::size_t inWord = flips > 64 * w ? std::min<std::size_t>(flips - 64 * w, 64) : 0;
      const std::uint64_t mask = inWord == 64 ? ~0ull : ((1ull << inWord) - 1);
      c.codes.push_back(c.query[w] ^ mask);
    }
  }
  return c;
}

TEST(HammingTopK, MatchesBruteForceOnRandomCodes) {
  for (std::size_t words = 1; words <= kHammingMaxWords; ++words) {
    for (std::size_t n : {1u, 7u, 9u, 300u, 301u, 1023u, 2500u}) {
      const Case c = randomCase(n, words, 31 * words + n);
      for (std::size_t k : {1u, 2u, 10u, 300u, 1024u}) expectTopKMatches(c, k);
    }
  }
}

TEST(HammingTopK, MatchesBruteForceAtProductionSize) {
  // 192-bit codes, K = 300 (the tracker's defaults, §4.2), n well past the first kernel blocks.
  const Case c = randomCase(20011, 3, 77);
  for (std::size_t k : {299u, 300u, 301u, 1024u}) expectTopKMatches(c, k);
}

TEST(HammingTopK, BreaksTiesByLowerIndex) {
  for (std::size_t pool : {1u, 2u, 5u, 40u}) {
    const Case c = tiesCase(5003, 3, pool, pool);
    for (std::size_t k : {1u, 3u, 300u, 1000u, 1024u}) expectTopKMatches(c, k);
  }
  const Case wide = tiesCase(3001, 8, 3, 11);
  for (std::size_t k : {17u, 1024u}) expectTopKMatches(wide, k);
}

TEST(HammingTopK, WorstCaseOrderWhereEveryCodeIsACandidate) {
  for (std::size_t words : {1u, 3u, 8u}) {
    for (bool falling : {true, false}) {
      const Case c = monotoneCase(12007, words, falling);
      for (std::size_t k : {1u, 300u, 1024u}) expectTopKMatches(c, k);
    }
  }
}

TEST(HammingTopK, ReturnsMinOfKNAndCap) {
  const Case c = randomCase(2000, 2, 3);
  expectTopKMatches(c, 5000);  // k above the cap: clamped to kHammingMaxK
  const Case small = randomCase(37, 4, 4);
  expectTopKMatches(small, 100);  // k > n: all n, sorted
  HammingCandidate out[1];
  EXPECT_EQ(hammingTopK(small.codes.data(), small.n(), 4, small.query.data(), 0, out), 0u);
  EXPECT_EQ(hammingTopK(small.codes.data(), 0, 4, small.query.data(), 10, out), 0u);
  EXPECT_EQ(hammingTopK(small.codes.data(), small.n(), 0, small.query.data(), 1, out), 0u);
  EXPECT_EQ(hammingTopK(small.codes.data(), 4, 9, small.query.data(), 1, out), 0u);
}

TEST(HammingTopK, DefaultEntryPointUsesTheActiveKernel) {
  const Case c = randomCase(4099, 3, 12);
  std::vector<HammingCandidate> a(300), b(300);
  ASSERT_EQ(hammingTopK(c.codes.data(), c.n(), 3, c.query.data(), 300, a.data()), 300u);
  ASSERT_EQ(hammingTopKWith(HammingKernel::Scalar, c.codes.data(), c.n(), 3, c.query.data(), 300,
                            b.data()),
            300u);
  for (std::size_t i = 0; i < 300; ++i) {
    EXPECT_EQ(a[i].index, b[i].index);
    EXPECT_EQ(a[i].distance, b[i].distance);
  }
}

}  // namespace
}  // namespace chromocap
