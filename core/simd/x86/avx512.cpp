// AVX-512 VPOPCNTDQ kernel (built with -mavx512f -mavx512bw -mavx512vpopcntdq; dispatch.cpp runs
// it only when cpuid reports all three).
//
// Eight codes of W words are 8W contiguous words, i.e. exactly W zmm loads; XOR against the query
// repeated with period W and one VPOPCNTQ per vector give the 8W word counts. The count of flat
// word f = c * W + w (code c, word w) sits in qword lane f % 8 of vector f / 8. Because a count is at
// most 64, the W count vectors are packed into 16-bit fields of one or two vectors (field
// (f % 8) * 4 + (f / 8) % 4 of pack (f / 8) / 4), and W VPERMW gather word w of all eight codes
// into lanes 0..7, where 16-bit adds produce the eight distances in place. This avoids both
// gathers and the 8-lane horizontal reductions a per-code loop would need.
// GCC 12's AVX-512 intrinsics initialise their "undefined" pass-through operands from themselves
// (`__m512i __Y = __Y;`), which -Wmaybe-uninitialized reports once inlined at -O2 (GCC bug
// 105593, fixed in GCC 13). The warning is about the header, not this code.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include "simd/hamming_kernels.h"
#include "simd/kernel_support.h"

namespace chromocap::simd {
namespace {

struct PermTable {
  alignas(64) std::uint16_t idx[8][32];
};

// Index vectors for VPERMW/VPERMT2W: idx[w][c] picks the count of word w of code c (c < 8).
template <int W>
constexpr PermTable makePermTable() {
  PermTable t{};
  for (int w = 0; w < W; ++w) {
    for (int c = 0; c < 8; ++c) {
      const int f = c * W + w;
      const int vec = f / 8;
      t.idx[w][c] = static_cast<std::uint16_t>((f % 8) * 4 + vec % 4 + 32 * (vec / 4));
    }
  }
  return t;
}

template <int W>
constexpr PermTable kPerm = makePermTable<W>();

template <int W>
struct Kernel {
  __m512i query[W];
  __m512i perm[W];

  explicit Kernel(const std::uint64_t* q) {
    alignas(64) std::uint64_t pattern[8 * W];
    for (int f = 0; f < 8 * W; ++f) pattern[f] = q[f % W];
    for (int j = 0; j < W; ++j) {
      query[j] = _mm512_load_si512(pattern + 8 * j);
      perm[j] = _mm512_load_si512(kPerm<W>.idx[j]);
    }
  }

  // Distances of 8 codes, given their W loaded vectors, in the low 8 u16 lanes.
  __m128i distances8(const __m512i (&v)[W]) const {
    __m512i pack0 = _mm512_setzero_si512();
    __m512i pack1 = _mm512_setzero_si512();
#pragma GCC unroll 8
    for (int j = 0; j < W; ++j) {
      const __m512i cnt = _mm512_popcnt_epi64(_mm512_xor_si512(v[j], query[j]));
      const __m512i field = _mm512_sll_epi64(cnt, _mm_cvtsi32_si128(16 * (j % 4)));
      if (j < 4) {
        pack0 = _mm512_or_si512(pack0, field);
      } else {
        pack1 = _mm512_or_si512(pack1, field);
      }
    }
    __m512i sum = _mm512_setzero_si512();
#pragma GCC unroll 8
    for (int w = 0; w < W; ++w) {
      const __m512i word = W <= 4 ? _mm512_permutexvar_epi16(perm[w], pack0)
                                  : _mm512_permutex2var_epi16(pack0, perm[w], pack1);
      sum = _mm512_add_epi16(sum, word);
    }
    return _mm512_castsi512_si128(sum);
  }

  void scan(const std::uint64_t* codes, std::size_t n, std::uint16_t* out) const {
    std::size_t i = 0;
    __m512i v[W];
    for (; i + 8 <= n; i += 8) {
      const std::uint64_t* p = codes + i * W;
#pragma GCC unroll 8
      for (int j = 0; j < W; ++j) v[j] = _mm512_loadu_si512(p + 8 * j);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), distances8(v));
    }
    if (i == n) return;
    // Tail of r < 8 codes: masked loads never touch memory past the last code.
    const std::size_t r = n - i;
    const std::size_t words = r * W;
    const std::uint64_t* p = codes + i * W;
    for (int j = 0; j < W; ++j) {
      const std::size_t first = 8 * static_cast<std::size_t>(j);
      const std::size_t live = words > first ? words - first : 0;
      const __mmask8 mask = live >= 8 ? static_cast<__mmask8>(0xFF)
                                      : static_cast<__mmask8>((1u << live) - 1u);
      v[j] = _mm512_maskz_loadu_epi64(mask, p + first);
    }
    alignas(16) std::uint16_t tail[8];
    _mm_store_si128(reinterpret_cast<__m128i*>(tail), distances8(v));
    for (std::size_t c = 0; c < r; ++c) out[i + c] = tail[c];
  }
};

template <int W>
void scan(const std::uint64_t* codes, std::size_t n, const std::uint64_t* query,
          std::uint16_t* out) {
  const Kernel<W> kernel(query);
  kernel.scan(codes, n, out);
}



}  // namespace

void hammingDistancesAvx512(const std::uint64_t* codes, std::size_t n, std::size_t words,
                            const std::uint64_t* query, std::uint16_t* out) {
  withWordCount(words, [&](auto w) { scan<decltype(w)::value>(codes, n, query, out); });
}

// Thirty-two lanes per step with one AVX512BW compare into a mask register.
std::size_t hammingBelowAvx512(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                               std::uint16_t* positions) {
  const __m512i b = _mm512_set1_epi16(static_cast<short>(bound));
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + 32 <= n; i += 32) {
    const __mmask32 mask = _mm512_cmplt_epu16_mask(_mm512_loadu_si512(d + i), b);
    if (mask != 0) count = emitBits(static_cast<std::uint32_t>(mask), i, positions, count);
  }
  for (; i < n; ++i) {
    if (d[i] < bound) positions[count++] = static_cast<std::uint16_t>(i);
  }
  return count;
}

}  // namespace chromocap::simd
