// The 40x40 tiny id map of §4.1: the key of every database entry and every query.
#pragma once

#include "chromocap/types.h"

#include <array>
#include <cstdint>

namespace chromocap {

inline constexpr int kTinySize = 40;
inline constexpr int kTinyPixels = kTinySize * kTinySize;

// Row-major colour ids (kBackground or 1..kColourCount).
struct TinyImage {
  std::array<std::uint8_t, kTinyPixels> ids{};

  std::uint8_t at(int x, int y) const { return ids[static_cast<std::size_t>(y * kTinySize + x)]; }
  std::uint8_t& at(int x, int y) { return ids[static_cast<std::size_t>(y * kTinySize + x)]; }
  friend bool operator==(const TinyImage&, const TinyImage&) = default;
};

// Patch centroids of a tiny image or an id map, in the pixel units of that image.
struct PatchCentroids {
  std::array<Vec2f, kPatchCount> position{};
  std::array<std::uint16_t, kPatchCount> pixelCount{};  // 0 = patch not visible
};

}  // namespace chromocap
