// SSE4.2-era kernel: the scalar loop with the hardware POPCNT instruction (built with -msse4.2
// -mpopcnt). For codes of a few words this is already close to the load throughput; the wider
// kernels win by doing the per-code reduction in vector registers.
#include <nmmintrin.h>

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
    long long d = 0;
    for (std::size_t w = 0; w < W; ++w) d += _mm_popcnt_u64(code[w] ^ q[w]);
    out[i] = static_cast<std::uint16_t>(d);
  }
}



}  // namespace

void hammingDistancesSse42(const std::uint64_t* codes, std::size_t n, std::size_t words,
                           const std::uint64_t* query, std::uint16_t* out) {
  withWordCount(words, [&](auto w) { scan<decltype(w)::value>(codes, n, query, out); });
}

// Sixteen lanes per step: two signed 16-bit compares packed to bytes, one movemask.
std::size_t hammingBelowSse42(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                              std::uint16_t* positions) {
  const __m128i b = _mm_set1_epi16(static_cast<short>(bound));
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m128i lo = _mm_cmplt_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(d + i)), b);
    const __m128i hi =
        _mm_cmplt_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(d + i + 8)), b);
    const auto mask = static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_packs_epi16(lo, hi)));
    if (mask != 0) count = emitBits(mask, i, positions, count);
  }
  for (; i < n; ++i) {
    if (d[i] < bound) positions[count++] = static_cast<std::uint16_t>(i);
  }
  return count;
}

}  // namespace chromocap::simd
