// The §5.1 window weight w = exp(-((u - u_max) / sigma_u)^2) as a table in Q16, built at
// compile time so that every architecture uses the same integers (private to core/locate).
#pragma once

#include <array>
#include <cstdint>

namespace chromocap::locate {

inline constexpr int kWeightStepsPerSigma = 64;  // table resolution: sigma_u / 64
inline constexpr int kWeightSigmas = 4;          // beyond 4 sigma_u, w < 2e-7: weight 0
inline constexpr int kWeightTableSize = kWeightStepsPerSigma * kWeightSigmas;
inline constexpr std::uint32_t kWeightOne = 1u << 16;

namespace detail {

// exp(-x) for 0 <= x <= 16: a Taylor series of exp(-x / 1024) squared ten times. Relative error
// below 1e-12, far under the Q16 rounding of the table.
constexpr double expNegative(double x) {
  const double y = -x / 1024.0;
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 12; ++k) {
    term *= y / k;
    sum += term;
  }
  for (int k = 0; k < 10; ++k) sum *= sum;
  return sum;
}

constexpr std::array<std::uint32_t, kWeightTableSize> makeWeightTable() {
  std::array<std::uint32_t, kWeightTableSize> table{};
  for (int i = 0; i < kWeightTableSize; ++i) {
    const double t = static_cast<double>(i) / kWeightStepsPerSigma;
    table[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(expNegative(t * t) * kWeightOne + 0.5);
  }
  return table;
}

}  // namespace detail

// weight[i] = round(2^16 exp(-(i / 64)^2)); index i = floor(64 (u_max - u) / sigma_u).
inline constexpr std::array<std::uint32_t, kWeightTableSize> kUniformityWeight = detail::makeWeightTable();

static_assert(kUniformityWeight[0] == kWeightOne);
static_assert(kUniformityWeight[kWeightStepsPerSigma] == 24109);  // 2^16 / e

}  // namespace chromocap::locate
