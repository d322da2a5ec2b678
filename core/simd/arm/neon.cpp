// NEON kernel for aarch64 and armv7 (-mfpu=neon-vfpv4), chosen at compile time.
//
// Per code: XOR 16 bytes at a time with the query, VCNT.8 gives byte popcounts (at most 8 per
// byte), which are accumulated as bytes over the code's words (at most 4 q-registers, so at most 32
// per byte: no overflow). An odd last word uses a d-register. The per-code reduction is done four
// codes at a time with widening pairwise adds (VPADDL.U8) and a pairwise-add tree across codes
// (VPADD.U16), which both ISAs have, so one source serves aarch64 and armv7.
#include "simd/hamming_kernels.h"

#if CHROMOCAP_SIMD_ARM && defined(__ARM_NEON)

#include <arm_neon.h>

namespace chromocap::simd {
namespace {

template <int W>
struct Kernel {
  static constexpr int kPairs = W / 2;
  static constexpr bool kOdd = (W % 2) != 0;
  uint8x16_t query[kPairs > 0 ? kPairs : 1];
  uint8x8_t last;

  explicit Kernel(const std::uint64_t* q) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(q);
    for (int j = 0; j < kPairs; ++j) query[j] = vld1q_u8(bytes + 16 * j);
    if (kPairs == 0) query[0] = vdupq_n_u8(0);
    last = kOdd ? vld1_u8(bytes + 8 * (W - 1)) : vdup_n_u8(0);
  }

  // Popcount of one code folded to four u16 partial sums.
  uint16x4_t partial(const std::uint64_t* code) const {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(code);
    uint8x16_t acc = vdupq_n_u8(0);
    for (int j = 0; j < kPairs; ++j) {
      acc = vaddq_u8(acc, vcntq_u8(veorq_u8(vld1q_u8(bytes + 16 * j), query[j])));
    }
    const uint16x8_t wide = vpaddlq_u8(acc);
    uint16x4_t sum = vadd_u16(vget_low_u16(wide), vget_high_u16(wide));
    if (kOdd) sum = vadd_u16(sum, vpaddl_u8(vcnt_u8(veor_u8(vld1_u8(bytes + 8 * (W - 1)), last))));
    return sum;
  }

  // Distances of four consecutive codes.
  uint16x4_t distances4(const std::uint64_t* p) const {
    const uint16x4_t a = partial(p);
    const uint16x4_t b = partial(p + W);
    const uint16x4_t c = partial(p + 2 * W);
    const uint16x4_t d = partial(p + 3 * W);
    return vpadd_u16(vpadd_u16(a, b), vpadd_u16(c, d));
  }

  void scan(const std::uint64_t* codes, std::size_t n, std::uint16_t* out) const {
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) vst1_u16(out + i, distances4(codes + i * W));
    if (i == n) return;
    const std::size_t r = n - i;
    std::uint64_t block[4 * W] = {};
    for (std::size_t f = 0; f < r * W; ++f) block[f] = codes[i * W + f];
    std::uint16_t tail[4];
    vst1_u16(tail, distances4(block));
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
  switch (words) {
    case 1: return scan<1>(codes, n, query, out);
    case 2: return scan<2>(codes, n, query, out);
    case 3: return scan<3>(codes, n, query, out);
    case 4: return scan<4>(codes, n, query, out);
    case 5: return scan<5>(codes, n, query, out);
    case 6: return scan<6>(codes, n, query, out);
    case 7: return scan<7>(codes, n, query, out);
    case 8: return scan<8>(codes, n, query, out);
    default: return;
  }
}

// Eight lanes per step: one compare, narrowed to bytes and tested as a single 64-bit lane.
std::size_t hammingBelowNeon(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                             std::uint16_t* positions) {
  const uint16x8_t b = vdupq_n_u16(bound);
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const uint8x8_t below = vmovn_u16(vcltq_u16(vld1q_u16(d + i), b));
    if (vget_lane_u64(vreinterpret_u64_u8(below), 0) == 0) continue;
    for (std::size_t j = i; j < i + 8; ++j) {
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
