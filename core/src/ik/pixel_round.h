// std::lround (halves away from zero) of a pixel coordinate, inline: the outline and
// correspondence builders round a few thousand positions a frame, and libm's lround is a call.
#pragma once

#include <cmath>
#include <cstdint>

namespace chromocap::ik {

// lround(v) to the bit, as an int: for |v| < 2^30 the truncation is exact, and so is
// v - trunc(v) (Sterbenz), so the fraction compares exactly with one half; anything larger (a
// vertex projected far off the frame) or not finite takes std::lround.
template <typename T>
inline int roundToPixel(T v) {
  if (!(std::abs(v) < T(1 << 30))) return static_cast<int>(std::lround(v));
  const auto i = static_cast<std::int32_t>(v);
  const T f = v - static_cast<T>(i);
  return i + (f >= T(0.5) ? 1 : 0) - (f <= T(-0.5) ? 1 : 0);
}

}  // namespace chromocap::ik
