// AVX2 kernel (built with -mavx2; no vector popcount on this ISA).
//
// Four codes of W words are W contiguous ymm loads. Per vector: XOR with the query repeated with
// period W, byte popcounts by the nibble lookup (VPSHUFB, W. Muła's method) and VPSADBW against
// zero, which leaves each word's count in its qword. The count of flat word f = c * W + w (code c,
// word w) is then in qword lane f % 4 of vector f / 4. Counts are at most 64, so the W vectors are
// packed into bytes (byte (f % 4) * 8 + f / 4 of one ymm); one cross-lane byte shuffle (two
// VPSHUFB and a lane swap) moves the counts of code c into the bytes of qword c, and a final
// VPSADBW sums them: four distances per W loads, no scalar reduction.
#include <immintrin.h>

#include "simd/hamming_kernels.h"
#include "simd/kernel_support.h"

namespace chromocap::simd {
namespace {

struct ShuffleTable {
  alignas(32) std::uint8_t sameHalf[32];   // VPSHUFB control reading the same 128-bit half
  alignas(32) std::uint8_t otherHalf[32];  // ... reading the swapped halves
};

template <int W>
constexpr ShuffleTable makeShuffleTable() {
  ShuffleTable t{};
  for (int d = 0; d < 32; ++d) {
    t.sameHalf[d] = 0x80;
    t.otherHalf[d] = 0x80;
  }
  for (int c = 0; c < 4; ++c) {
    for (int w = 0; w < W; ++w) {
      const int f = c * W + w;
      const int src = (f % 4) * 8 + f / 4;
      const int dst = c * 8 + w;
      const auto inHalf = static_cast<std::uint8_t>(src % 16);
      if (src / 16 == dst / 16) {
        t.sameHalf[dst] = inHalf;
      } else {
        t.otherHalf[dst] = inHalf;
      }
    }
  }
  return t;
}

template <int W>
constexpr ShuffleTable kShuffle = makeShuffleTable<W>();

inline __m256i wordPopcounts(__m256i x) {
  const __m256i lut = _mm256_setr_epi8(0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4,  //
                                       0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4);
  const __m256i low = _mm256_set1_epi8(0x0f);
  const __m256i lo = _mm256_and_si256(x, low);
  const __m256i hi = _mm256_and_si256(_mm256_srli_epi16(x, 4), low);
  const __m256i bytes = _mm256_add_epi8(_mm256_shuffle_epi8(lut, lo), _mm256_shuffle_epi8(lut, hi));
  return _mm256_sad_epu8(bytes, _mm256_setzero_si256());
}

template <int W>
struct Kernel {
  __m256i query[W];
  __m256i sameHalf;
  __m256i otherHalf;

  explicit Kernel(const std::uint64_t* q) {
    alignas(32) std::uint64_t pattern[4 * W];
    for (int f = 0; f < 4 * W; ++f) pattern[f] = q[f % W];
    for (int j = 0; j < W; ++j) {
      query[j] = _mm256_load_si256(reinterpret_cast<const __m256i*>(pattern + 4 * j));
    }
    sameHalf = _mm256_load_si256(reinterpret_cast<const __m256i*>(kShuffle<W>.sameHalf));
    otherHalf = _mm256_load_si256(reinterpret_cast<const __m256i*>(kShuffle<W>.otherHalf));
  }

  // Distances of 4 codes (p points at 4W words) in the four qword lanes.
  __m256i distances4(const std::uint64_t* p) const {
    __m256i packed = _mm256_setzero_si256();
#pragma GCC unroll 8
    for (int j = 0; j < W; ++j) {
      const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 4 * j));
      const __m256i cnt = wordPopcounts(_mm256_xor_si256(v, query[j]));
      packed = _mm256_or_si256(packed, _mm256_sll_epi64(cnt, _mm_cvtsi32_si128(8 * j)));
    }
    const __m256i swapped = _mm256_permute4x64_epi64(packed, 0x4E);
    const __m256i perCode = _mm256_or_si256(_mm256_shuffle_epi8(packed, sameHalf),
                                            _mm256_shuffle_epi8(swapped, otherHalf));
    return _mm256_sad_epu8(perCode, _mm256_setzero_si256());
  }

  // Eight distances (as u16) from two groups of four.
  __m128i distances8(const std::uint64_t* p) const {
    const __m256i a = distances4(p);
    const __m256i b = distances4(p + 4 * W);
    // Lanes hold values < 2^16: merge b's qwords into the upper dwords of a's, then pick
    // dwords 0,2,4,6 (a) and 1,3,5,7 (b) and narrow to u16.
    const __m256i both = _mm256_or_si256(a, _mm256_slli_epi64(b, 32));
    const __m256i order = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
    const __m256i dwords = _mm256_permutevar8x32_epi32(both, order);
    return _mm_packus_epi32(_mm256_castsi256_si128(dwords), _mm256_extracti128_si256(dwords, 1));
  }

  void scan(const std::uint64_t* codes, std::size_t n, std::uint16_t* out) const {
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), distances8(codes + i * W));
    }
    if (i == n) return;
    // Tail of r < 8 codes, copied into a zero-padded block so no load passes the last code.
    const std::size_t r = n - i;
    alignas(32) std::uint64_t block[8 * W] = {};
    for (std::size_t f = 0; f < r * W; ++f) block[f] = codes[i * W + f];
    alignas(16) std::uint16_t tail[8];
    _mm_store_si128(reinterpret_cast<__m128i*>(tail), distances8(block));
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

void hammingDistancesAvx2(const std::uint64_t* codes, std::size_t n, std::size_t words,
                          const std::uint64_t* query, std::uint16_t* out) {
  withWordCount(words, [&](auto w) { scan<decltype(w)::value>(codes, n, query, out); });
}

// Thirty-two lanes per step: two 16-lane compares, packed to bytes (VPACKSSWB interleaves the
// 128-bit halves, VPERMQ restores the order), one movemask.
std::size_t hammingBelowAvx2(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                             std::uint16_t* positions) {
  const __m256i b = _mm256_set1_epi16(static_cast<short>(bound));
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + 32 <= n; i += 32) {
    const __m256i lo =
        _mm256_cmpgt_epi16(b, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(d + i)));
    const __m256i hi =
        _mm256_cmpgt_epi16(b, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(d + i + 16)));
    const __m256i packed = _mm256_permute4x64_epi64(_mm256_packs_epi16(lo, hi), 0xD8);
    const auto mask = static_cast<std::uint32_t>(_mm256_movemask_epi8(packed));
    if (mask != 0) count = emitBits(mask, i, positions, count);
  }
  for (; i < n; ++i) {
    if (d[i] < bound) positions[count++] = static_cast<std::uint16_t>(i);
  }
  return count;
}

}  // namespace chromocap::simd
