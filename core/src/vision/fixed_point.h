// Small exact integer helpers shared by the bit-exact vision code (private to core/vision).
#pragma once

#include <cmath>
#include <cstdint>

namespace chromocap::vision {

// Floor and ceiling of a / b for b > 0, correct for negative a (C++ '/' truncates to zero).
constexpr std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}
constexpr std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return -floorDiv(-a, b); }

// floor(sqrt(v)) for v >= 0, exact for every int64 (bitwise method, no floating point).
constexpr std::uint64_t isqrt(std::uint64_t v) {
  std::uint64_t result = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= result + bit) {
      v -= result + bit;
      result = (result >> 1) + bit;
    } else {
      result >>= 1;
    }
    bit >>= 2;
  }
  return result;
}

// A float converted once to fixed point with `fractionBits`, rounding half away from zero.
// Multiplying a float by a power of two is exact and llround is exactly specified, so every
// architecture gets the same integer.
inline std::int64_t toFixed(float v, int fractionBits) {
  return std::llround(static_cast<double>(v) * static_cast<double>(std::int64_t{1} << fractionBits));
}

}  // namespace chromocap::vision
