// The white balance W of §5.2 and §5.3.5: a 3x3 matrix taking camera RGB to the RGB of the
// colour model, W = argmin_W sum_k w_k ||W p'_k - mu_k||^2 over matched pairs of an observed
// mean colour p'_k and the model's mean mu_k (manual labels, the automatic peak alignment, or
// the rasterized final pose of the previous frame). No allocation.
#pragma once

#include "chromocap/types.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>

namespace chromocap {

// Solves the weighted least-squares problem above (the normal equations, one 3x3 system
// shared by the three rows of W). Needs at least three pairs whose observed colours span RGB
// (a well-conditioned sum of w_k p'_k p'_k^T); otherwise returns false and leaves `w` as it
// was. Spans must have equal sizes; weights must be >= 0.
bool solveWhiteBalance(std::span<const Vec3f> observed, std::span<const Vec3f> model,
                       std::span<const float> weights, Mat3f& w);

// W in Q12 fixed point, applied per pixel before the colour lookup tables (§5.3.1), so a new W
// costs nothing: the tables depend only on the colour model. Each output channel is
// round(sum_j W_ij I_j) with W_ij rounded to 1/4096, saturated to 0..255; integer arithmetic,
// so every architecture gets the same bytes. Entries are clamped to +-kMaxWhiteBalanceGain
// (no illuminant needs more; it keeps the sums inside int32).
inline constexpr float kMaxWhiteBalanceGain = 64.0f;
inline constexpr int kWhiteBalanceFractionBits = 12;

struct WhiteBalanceQ12 {
  std::array<std::int32_t, 9> m{4096, 0, 0, 0, 4096, 0, 0, 0, 4096};  // row-major

  static WhiteBalanceQ12 fromMatrix(const Mat3f& w);
  Mat3f toMatrix() const;
  bool isIdentity() const { return *this == WhiteBalanceQ12{}; }

  void apply(const std::uint8_t* rgb, std::uint8_t* out) const {
    constexpr std::int32_t kHalf = 1 << (kWhiteBalanceFractionBits - 1);
    for (int i = 0; i < 3; ++i) {
      const std::int32_t v = m[3 * i] * rgb[0] + m[3 * i + 1] * rgb[1] + m[3 * i + 2] * rgb[2];
      out[i] = static_cast<std::uint8_t>(std::clamp((v + kHalf) >> kWhiteBalanceFractionBits, 0, 255));
    }
  }
  friend bool operator==(const WhiteBalanceQ12&, const WhiteBalanceQ12&) = default;
};

// apply() with the coefficients held in registers, for inner loops that write bytes (a byte
// store may alias anything, so a loop calling apply() reloads the matrix every pixel).
class WhiteBalanceKernel {
 public:
  explicit WhiteBalanceKernel(const WhiteBalanceQ12& w)
      : m0_(w.m[0]), m1_(w.m[1]), m2_(w.m[2]), m3_(w.m[3]), m4_(w.m[4]), m5_(w.m[5]),
        m6_(w.m[6]), m7_(w.m[7]), m8_(w.m[8]) {}
  // The white-balanced channels, each 0..255 (identical to WhiteBalanceQ12::apply).
  void operator()(const std::uint8_t* rgb, int& r, int& g, int& b) const {
    constexpr std::int32_t kHalf = 1 << (kWhiteBalanceFractionBits - 1);
    const std::int32_t i0 = rgb[0], i1 = rgb[1], i2 = rgb[2];
    r = std::clamp((m0_ * i0 + m1_ * i1 + m2_ * i2 + kHalf) >> kWhiteBalanceFractionBits, 0, 255);
    g = std::clamp((m3_ * i0 + m4_ * i1 + m5_ * i2 + kHalf) >> kWhiteBalanceFractionBits, 0, 255);
    b = std::clamp((m6_ * i0 + m7_ * i1 + m8_ * i2 + kHalf) >> kWhiteBalanceFractionBits, 0, 255);
  }

 private:
  std::int32_t m0_, m1_, m2_, m3_, m4_, m5_, m6_, m7_, m8_;
};

}  // namespace chromocap
