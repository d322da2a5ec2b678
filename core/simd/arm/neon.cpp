// NEON kernel for aarch64 and armv7 (-mfpu=neon-vfpv4), chosen at compile time.
//
// Two codes of W words are W q-registers (2W contiguous words). XOR with the query repeated with
// period W and VCNT.8 give byte popcounts. Register j holds flats 2j and 2j+1 (flat f = c * W + w),
// so it belongs wholly to code A, wholly to code B, or (odd W, j = (W-1)/2) half to each. Counts
// are summed as bytes per code (at most 4 registers of at most 8 per byte: no overflow), widened
// once with VPADDL.U8, and one pairwise add of A with B, plus the straddling register, leaves
// [4 partial sums of A, 4 of B] in one u16x8. Three more pairwise adds fold four such pairs into
// eight distances. About 7 instructions per 192-bit code instead of 15 for a per-code reduction.
// aarch64 has a q-register pairwise add (ADDP .8h); armv7 builds it from two d-register VPADDs.
#include "simd/hamming_kernels.h"
#include "simd/kernel_support.h"

#if CHROMOCAP_SIMD_ARM && defined(__ARM_NEON)

#include <arm_neon.h>

namespace chromocap::simd {
namespace {

// Pairwise add of two u16x8: [a0+a1, a2+a3, a4+a5, a6+a7, b0+b1, ...] (vpaddq_u16 on aarch64).
inline uint16x8_t pairwiseAdd(uint16x8_t a, uint16x8_t b) {
#if defined(__aarch64__)
  return vpaddq_u16(a, b);
#else
  return vcombine_u16(vpadd_u16(vget_low_u16(a), vget_high_u16(a)),
                      vpadd_u16(vget_low_u16(b), vget_high_u16(b)));
#endif
}

template <int W>
struct Kernel {
  static constexpr int kStraddle = (W % 2) != 0 ? (W - 1) / 2 : -1;  // register shared by A and B
  uint8x16_t query[W];

  explicit Kernel(const std::uint64_t* q) {
    std::uint64_t pattern[2 * W];
    for (int f = 0; f < 2 * W; ++f) pattern[f] = q[f % W];
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(pattern);
    for (int j = 0; j < W; ++j) query[j] = vld1q_u8(bytes + 16 * j);
  }

  // Codes A and B (p points at 2W words): [4 partial sums of A, 4 of B].
  uint16x8_t pair(const std::uint64_t* p) const {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(p);
    uint8x16_t accA = vdupq_n_u8(0);
    uint8x16_t accB = vdupq_n_u8(0);
    uint16x8_t shared = vdupq_n_u16(0);
    for (int j = 0; j < W; ++j) {
      const uint8x16_t cnt = vcntq_u8(veorq_u8(vld1q_u8(bytes + 16 * j), query[j]));
      if (j == kStraddle) {
        shared = vpaddlq_u8(cnt);
      } else if (2 * j + 1 < W) {
        accA = vaddq_u8(accA, cnt);
      } else {
        accB = vaddq_u8(accB, cnt);
      }
    }
    return vaddq_u16(pairwiseAdd(vpaddlq_u8(accA), vpaddlq_u8(accB)), shared);
  }

  // Distances of eight consecutive codes.
  uint16x8_t distances8(const std::uint64_t* p) const {
    const uint16x8_t ab = pair(p);
    const uint16x8_t cd = pair(p + 2 * W);
    const uint16x8_t ef = pair(p + 4 * W);
    const uint16x8_t gh = pair(p + 6 * W);
    return pairwiseAdd(pairwiseAdd(ab, cd), pairwiseAdd(ef, gh));
  }

void scan(const std::uint64_t* codes, std::size_t n, std::uint16_t* out) const {
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) vst1q_u16(out + i, distances8(codes + i * W));
    if (i == n) return;
    // Tail of r < 8 codes, copied into a zero-padded block so no load passes the last code.
    const std::size_t r = n - i;
    std::uint64_t block[8 * W] = {};
    for (std::size_t f = 0; f < r * W; ++f) block[f] = codes[i * W + f];
    std::uint16_t tail[8];
    vst1q_u16(tail, distances8(block));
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

void hammingDistancesNeon(const std::uint64_t* codes, std::size_t n, std::size_t words,
                          const std::uint64_t* query, std::uint16_t* out) {
  withWordCount(words, [&](auto w) { scan<decltype(w)::value>(codes, n, query, out); });
}

// Sixteen lanes per step: two compares merged, narrowed to bytes and tested as one 64-bit lane;
// only a step with a survivor looks at its lanes one by one.
std::size_t hammingBelowNeon(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                             std::uint16_t* positions) {
  const uint16x8_t b = vdupq_n_u16(bound);
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const uint16x8_t below =
        vorrq_u16(vcltq_u16(vld1q_u16(d + i), b), vcltq_u16(vld1q_u16(d + i + 8), b));
    if (vget_lane_u64(vreinterpret_u64_u8(vmovn_u16(below)), 0) == 0) continue;
    for (std::size_t j = i; j < i + 16; ++j) {
      if (d[j] < bound) positions[count++] = static_cast<std::uint16_t>(j);
    }
  }
  for (; i < n; ++i) {
    if (d[i] < bound) positions[count++] = static_cast<std::uint16_t>(i);
  }
  return count;
}

}  // namespace chromocap::simd

#endif
