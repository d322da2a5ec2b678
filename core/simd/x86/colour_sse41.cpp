// SSE4.1 white balance + table index (built with -msse4.1), 16 pixels a step: PSHUFB splits
// the packed RGB into planes, PMADDWD forms m_i0 R + m_i1 G and m_i2 B + 1/2 in 32 bits (exact:
// 16-bit coefficients times 8-bit channels), an arithmetic shift takes the Q12 fraction off, and
// a signed pack plus PMINSW/PMAXSW saturate to 0..255 as the scalar clamp does. The tail goes
// through the scalar reference.
#include <smmintrin.h>

#include "simd/colour_kernels.h"

namespace chromocap::simd {
namespace {

// PSHUFB controls: mask 3 ch + block takes channel `ch` of the pixels in 16-byte block
// `block` (of three) to their places among 16 pixels; 0x80 (zero) elsewhere.
struct PlaneMasks {
  alignas(16) std::int8_t c[9][16];
};

constexpr PlaneMasks makePlaneMasks() {
  PlaneMasks p{};
  for (int ch = 0; ch < 3; ++ch) {
    for (int block = 0; block < 3; ++block) {
      for (int j = 0; j < 16; ++j) {
        const int s = 3 * j + ch;
        p.c[3 * ch + block][j] = static_cast<std::int8_t>(s / 16 == block ? s % 16 : -128);
      }
    }
  }
  return p;
}

constexpr PlaneMasks kPlaneMasks = makePlaneMasks();

__m128i planeMask(int ch, int block) {
  return _mm_load_si128(reinterpret_cast<const __m128i*>(kPlaneMasks.c[3 * ch + block]));
}

struct Row {
  __m128i rg, bh;  // (m_i0, m_i1) and (m_i2, 2^11) pairs, 16-bit
};

// Four pixels of one output channel: (rg . RG pairs + bh . (B, 1) pairs) >> 12, 32-bit lanes.
__m128i channel4(const Row& row, __m128i rgPairs, __m128i bOnePairs) {
  const __m128i v = _mm_add_epi32(_mm_madd_epi16(rgPairs, row.rg), _mm_madd_epi16(bOnePairs, row.bh));
  return _mm_srai_epi32(v, kColourKernelFractionBits);
}

}  // namespace

void colourIndexSse41(const std::uint8_t* rgb, std::size_t n, const std::int32_t* m,
                      std::uint16_t* index) {
  const __m128i r0 = planeMask(0, 0), r1 = planeMask(0, 1), r2 = planeMask(0, 2);
  const __m128i g0 = planeMask(1, 0), g1 = planeMask(1, 1), g2 = planeMask(1, 2);
  const __m128i b0 = planeMask(2, 0), b1 = planeMask(2, 1), b2 = planeMask(2, 2);
  const auto pair = [](std::int32_t lo, std::int32_t hi) {
    return _mm_set1_epi32(static_cast<std::int32_t>((static_cast<std::uint32_t>(hi) << 16) |
                                                    (static_cast<std::uint32_t>(lo) & 0xFFFFu)));
  };
  constexpr std::int32_t kHalf = 1 << (kColourKernelFractionBits - 1);
  const Row rows[3] = {{pair(m[0], m[1]), pair(m[2], kHalf)},
                       {pair(m[3], m[4]), pair(m[5], kHalf)},
                       {pair(m[6], m[7]), pair(m[8], kHalf)}};
  const __m128i zero = _mm_setzero_si128(), one = _mm_set1_epi16(1), max = _mm_set1_epi16(255);
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16, rgb += 48) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rgb));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rgb + 16));
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rgb + 32));
    const __m128i R = _mm_or_si128(_mm_or_si128(_mm_shuffle_epi8(a, r0), _mm_shuffle_epi8(b, r1)), _mm_shuffle_epi8(c, r2));
    const __m128i G = _mm_or_si128(_mm_or_si128(_mm_shuffle_epi8(a, g0), _mm_shuffle_epi8(b, g1)), _mm_shuffle_epi8(c, g2));
    const __m128i B = _mm_or_si128(_mm_or_si128(_mm_shuffle_epi8(a, b0), _mm_shuffle_epi8(b, b1)), _mm_shuffle_epi8(c, b2));
    for (int half = 0; half < 2; ++half) {
      // Eight pixels: channels widened to 16 bits, then (R, G) and (B, 1) pairs of four.
      const __m128i r16 = half == 0 ? _mm_unpacklo_epi8(R, zero) : _mm_unpackhi_epi8(R, zero);
      const __m128i g16 = half == 0 ? _mm_unpacklo_epi8(G, zero) : _mm_unpackhi_epi8(G, zero);
      const __m128i b16 = half == 0 ? _mm_unpacklo_epi8(B, zero) : _mm_unpackhi_epi8(B, zero);
      const __m128i rgLo = _mm_unpacklo_epi16(r16, g16), rgHi = _mm_unpackhi_epi16(r16, g16);
      const __m128i bLo = _mm_unpacklo_epi16(b16, one), bHi = _mm_unpackhi_epi16(b16, one);
      __m128i out[3];
      for (int k = 0; k < 3; ++k) {
        // |value| < 2^13 after the shift, so the signed pack does not saturate; then 0..255.
        const __m128i v = _mm_packs_epi32(channel4(rows[k], rgLo, bLo), channel4(rows[k], rgHi, bHi));
        out[k] = _mm_srli_epi16(_mm_max_epi16(_mm_min_epi16(v, max), zero), 8 - kColourKernelBits);
      }
      const __m128i idx = _mm_or_si128(_mm_or_si128(_mm_slli_epi16(out[0], 2 * kColourKernelBits),
                                                    _mm_slli_epi16(out[1], kColourKernelBits)),
                                       out[2]);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(index + i + 8 * static_cast<std::size_t>(half)), idx);
    }
  }
  colourIndexScalar(rgb, n - i, m, index + i);
}

}  // namespace chromocap::simd
