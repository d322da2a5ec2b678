// Fixed-point units shared by every wire format (HID vendor report, CAN, CAN FD) so a value
// means the same on each: lengths 0.1 mm, angles 1e-4 rad, both in int16; confidence in
// uint16 (HID) or 1/250 steps (CAN). Conversions saturate instead of wrapping, and map NaN to
// zero, so a bad float can never become a wild value on the bus.
#pragma once

#include <cmath>
#include <cstdint>

namespace chromocap::platform::fixed {

inline constexpr float kLengthLsbMm = 0.1f;     // int16: +-3276.7 mm
inline constexpr float kAngleLsbRad = 1e-4f;    // int16: +-3.2767 rad (covers +-pi)

// Rounds v / lsb to the nearest integer in [lo, hi].
inline std::int32_t quantise(float v, float lsb, std::int32_t lo, std::int32_t hi) {
  if (!std::isfinite(v)) return std::isnan(v) ? 0 : (v > 0 ? hi : lo);
  const float q = std::nearbyint(v / lsb);
  if (q <= static_cast<float>(lo)) return lo;
  if (q >= static_cast<float>(hi)) return hi;
  return static_cast<std::int32_t>(q);
}

inline std::int16_t lengthToQ(float mm) {
  return static_cast<std::int16_t>(quantise(mm, kLengthLsbMm, -32768, 32767));
}
inline std::int16_t angleToQ(float rad) {
  return static_cast<std::int16_t>(quantise(rad, kAngleLsbRad, -32768, 32767));
}
inline float lengthFromQ(std::int16_t q) { return static_cast<float>(q) * kLengthLsbMm; }
inline float angleFromQ(std::int16_t q) { return static_cast<float>(q) * kAngleLsbRad; }

// Confidence 0..1 as 0..65535 (HID vendor report).
inline std::uint16_t confidenceToQ16(float c) {
  return static_cast<std::uint16_t>(quantise(c, 1.0f / 65535.0f, 0, 65535));
}
inline float confidenceFromQ16(std::uint16_t q) { return static_cast<float>(q) / 65535.0f; }

}  // namespace chromocap::platform::fixed
