// The reference Hamming scan: plain C++20, no ISA assumptions. Every other kernel is tested
// against this one (tests/core/simd/hamming_kernels_test.cpp).
#include <bit>
#include <cstring>

#include "simd/hamming_kernels.h"
#include "simd/kernel_support.h"

namespace chromocap::simd {
namespace {

template <std::size_t W>
void scan(const std::uint64_t* codes, std::size_t n, const std::uint64_t* query,
          std::uint16_t* out) {
  std::uint64_t q[W];
  for (std::size_t w = 0; w < W; ++w) q[w] = query[w];
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t* code = codes + i * W;
    unsigned d = 0;
    for (std::size_t w = 0; w < W; ++w) d += static_cast<unsigned>(std::popcount(code[w] ^ q[w]));
    out[i] = static_cast<std::uint16_t>(d);
  }
}

}  // namespace

void hammingDistancesScalar(const std::uint64_t* codes, std::size_t n, std::size_t words,
                            const std::uint64_t* query, std::uint16_t* out) {
  withWordCount(words, [&](auto w) { scan<decltype(w)::value>(codes, n, query, out); });
}

// Four lanes per 64-bit word (SWAR): lane x < bound iff the high bit of (x | 0x8000) - bound is
// clear, and no lane borrows from its neighbour because both are below 0x8000.
std::size_t hammingBelowScalar(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                               std::uint16_t* positions) {
  constexpr std::uint64_t kHigh = 0x8000800080008000ull;
  const std::uint64_t bounds = 0x0001000100010001ull * bound;
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    std::uint64_t lanes;
    std::memcpy(&lanes, d + i, sizeof lanes);
    if ((((lanes | kHigh) - bounds) & kHigh) == kHigh) continue;
    for (std::size_t j = i; j < i + 4; ++j) {
      if (d[j] < bound) positions[count++] = static_cast<std::uint16_t>(j);
    }
  }
  for (; i < n; ++i) {
    if (d[i] < bound) positions[count++] = static_cast<std::uint16_t>(i);
  }
  return count;
}

}  // namespace chromocap::simd
