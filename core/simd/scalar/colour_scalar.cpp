// The reference white balance + table index (colour_kernels.h): WhiteBalanceQ12::apply and
// colourLutIndex, written out. Every other kernel is tested against this one.
#include "simd/colour_kernels.h"

namespace chromocap::simd {

void colourIndexScalar(const std::uint8_t* rgb, std::size_t n, const std::int32_t* m,
                       std::uint16_t* index) {
  constexpr std::int32_t kHalf = 1 << (kColourKernelFractionBits - 1);
  constexpr int kShift = 8 - kColourKernelBits;
  const std::int32_t m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6],
                     m7 = m[7], m8 = m[8];
  const auto channel = [](std::int32_t v) {
    v >>= kColourKernelFractionBits;
    return v < 0 ? 0 : v > 255 ? 255 : v;
  };
  for (std::size_t i = 0; i < n; ++i, rgb += 3) {
    const std::int32_t r = rgb[0], g = rgb[1], b = rgb[2];
    const std::int32_t cr = channel(m0 * r + m1 * g + m2 * b + kHalf);
    const std::int32_t cg = channel(m3 * r + m4 * g + m5 * b + kHalf);
    const std::int32_t cb = channel(m6 * r + m7 * g + m8 * b + kHalf);
    index[i] = static_cast<std::uint16_t>(((cr >> kShift) << (2 * kColourKernelBits)) |
                                          ((cg >> kShift) << kColourKernelBits) | (cb >> kShift));
  }
}

}  // namespace chromocap::simd
