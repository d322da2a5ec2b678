// NEON white balance + table index, 16 pixels a step: VLD3 splits the packed RGB into planes,
// VMULL/VMLAL form sum_j m_ij I_j in 32 bits (exact: 16-bit coefficients times 8-bit
// channels), VRSHRN adds 2^11 and shifts the Q12 fraction off (the value fits in 16 bits, so
// the narrowing is exact), and VQMOVUN saturates to 0..255 as the scalar clamp does. The tail
// goes through the scalar reference.
#include <arm_neon.h>

#include "simd/colour_kernels.h"

namespace chromocap::simd {
namespace {

struct Coefficients {
  int16x4_t c0, c1, c2;
};

// Eight pixels of one output channel, 0..255.
uint8x8_t channel8(const Coefficients& k, int16x8_t r, int16x8_t g, int16x8_t b) {
  int32x4_t lo = vmull_s16(vget_low_s16(r), k.c0);
  lo = vmlal_s16(lo, vget_low_s16(g), k.c1);
  lo = vmlal_s16(lo, vget_low_s16(b), k.c2);
  int32x4_t hi = vmull_s16(vget_high_s16(r), k.c0);
  hi = vmlal_s16(hi, vget_high_s16(g), k.c1);
  hi = vmlal_s16(hi, vget_high_s16(b), k.c2);
  const int16x8_t v = vcombine_s16(vrshrn_n_s32(lo, kColourKernelFractionBits),
                                   vrshrn_n_s32(hi, kColourKernelFractionBits));
  return vqmovun_s16(v);
}

}  // namespace

void colourIndexNeon(const std::uint8_t* rgb, std::size_t n, const std::int32_t* m,
                     std::uint16_t* index) {
  const auto dup = [](std::int32_t v) { return vdup_n_s16(static_cast<std::int16_t>(v)); };
  const Coefficients rows[3] = {{dup(m[0]), dup(m[1]), dup(m[2])},
                                {dup(m[3]), dup(m[4]), dup(m[5])},
                                {dup(m[6]), dup(m[7]), dup(m[8])}};
  constexpr int kShift = 8 - kColourKernelBits;
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16, rgb += 48) {
    const uint8x16x3_t px = vld3q_u8(rgb);
    for (int half = 0; half < 2; ++half) {
      const uint8x8_t r8 = half == 0 ? vget_low_u8(px.val[0]) : vget_high_u8(px.val[0]);
      const uint8x8_t g8 = half == 0 ? vget_low_u8(px.val[1]) : vget_high_u8(px.val[1]);
      const uint8x8_t b8 = half == 0 ? vget_low_u8(px.val[2]) : vget_high_u8(px.val[2]);
      const int16x8_t r = vreinterpretq_s16_u16(vmovl_u8(r8));
      const int16x8_t g = vreinterpretq_s16_u16(vmovl_u8(g8));
      const int16x8_t b = vreinterpretq_s16_u16(vmovl_u8(b8));
      const uint16x8_t cr = vmovl_u8(vshr_n_u8(channel8(rows[0], r, g, b), kShift));
      const uint16x8_t cg = vmovl_u8(vshr_n_u8(channel8(rows[1], r, g, b), kShift));
      const uint16x8_t cb = vmovl_u8(vshr_n_u8(channel8(rows[2], r, g, b), kShift));
      const uint16x8_t idx = vorrq_u16(vorrq_u16(vshlq_n_u16(cr, 2 * kColourKernelBits),
                                                 vshlq_n_u16(cg, kColourKernelBits)),
                                       cb);
      vst1q_u16(index + i + 8 * static_cast<std::size_t>(half), idx);
    }
  }
  colourIndexScalar(rgb, n - i, m, index + i);
}

}  // namespace chromocap::simd
