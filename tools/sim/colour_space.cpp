#include "sim/colour_space.h"

#include <algorithm>
#include <cmath>

namespace chromocap::sim {

float srgbToLinear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float l) {
  l = std::clamp(l, 0.0f, 1.0f);
  return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

Vec3f srgb8ToLinear(const std::array<std::uint8_t, 3>& rgb) {
  return {srgbToLinear(rgb[0] / 255.0f), srgbToLinear(rgb[1] / 255.0f), srgbToLinear(rgb[2] / 255.0f)};
}

SrgbEncoder::SrgbEncoder() {
  for (int i = 0; i <= kSize; ++i) {
    table_[static_cast<std::size_t>(i)] = 255.0f * linearToSrgb(static_cast<float>(i) / kSize);
  }
}

float SrgbEncoder::encode255(float linear) const {
  const float t = std::clamp(linear, 0.0f, 1.0f) * kSize;
  const int i = std::min(static_cast<int>(t), kSize - 1);
  const float f = t - static_cast<float>(i);
  const float a = table_[static_cast<std::size_t>(i)], b = table_[static_cast<std::size_t>(i) + 1];
  return a + (b - a) * f;
}

}  // namespace chromocap::sim
