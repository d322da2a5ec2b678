// sRGB <-> linear conversions (IEC 61966-2-1). Shading happens in linear light; the camera
// delivers sRGB-encoded 8-bit values.
#pragma once

#include "chromocap/types.h"

#include <array>
#include <cstdint>

namespace chromocap::sim {

float srgbToLinear(float encoded);  // both in [0, 1]
float linearToSrgb(float linear);   // clamps to [0, 1]

Vec3f srgb8ToLinear(const std::array<std::uint8_t, 3>& rgb);

// Table-driven linearToSrgb for the per-pixel path (16k entries, interpolated; within 0.01 of
// the exact curve in 8-bit units). Returns the encoded value scaled to 0..255, unclamped above
// by noise handling: inputs are clamped to [0, 1] first.
class SrgbEncoder {
 public:
  SrgbEncoder();
  float encode255(float linear) const;

 private:
  static constexpr int kSize = 16384;
  std::array<float, kSize + 1> table_{};
};

}  // namespace chromocap::sim
