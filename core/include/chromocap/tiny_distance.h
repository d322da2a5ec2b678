// The Hausdorff-like tiny-image distance of §4.1.3 (Figure 4-4), in fixed point.
//
//   d(a -> b) = (1 / |C_a|) sum over glove pixels (x, y) of a of
//               min(dist to the nearest pixel of b with the same colour, kDistanceCap)
//   d(a, b)   = d(a -> b) + d(b -> a)
//
// The thesis averages the two divergences; we add them (same ordering, one bit more
// precision). Results are Q8 tiny pixels in a uint32: divide by kTinyDistanceOne for pixels.
// Integer arithmetic throughout (square roots from a compile-time table), so a distance is
// bit-identical on x86, aarch64 and armhf.
#pragma once

#include "chromocap/distance_field.h"
#include "chromocap/tiny_image.h"

#include <cstdint>

namespace chromocap {

inline constexpr int kTinyDistanceFractionBits = 8;
inline constexpr std::uint32_t kTinyDistanceOne = 1u << kTinyDistanceFractionBits;  // 1 px

constexpr float tinyDistanceToPixels(std::uint32_t d) {
  return static_cast<float>(d) / static_cast<float>(kTinyDistanceOne);
}

// round(sqrt(s) * kTinyDistanceOne) for a capped squared distance s in 0..kDistanceCapSquared.
std::uint32_t sqrtQ8(std::uint16_t squared);

// d(a -> b), given b's distance field. Each pixel's distance is rounded to Q8 before the sum;
// the mean is rounded to nearest. An image without glove pixels diverges by 0 from anything;
// the other direction then charges each of the other image's pixels the cap, so
// d(empty, b) = kDistanceCap px for a non-empty b and d(empty, empty) = 0.
std::uint32_t tinyDivergence(const TinyImage& a, const TinyDistanceField& fieldOfB);

// d(a, b) = d(a -> b) + d(b -> a): symmetric, 0 for identical images, at most 2 kDistanceCap px.
std::uint32_t tinyDistance(const TinyImage& a, const TinyDistanceField& fa, const TinyImage& b,
                           const TinyDistanceField& fb);

// The L2 baseline of §4.1.3 for id maps: the number of pixels whose ids differ (glove or
// background), times kTinyDistanceOne so it shares the unit constant.
std::uint32_t tinyL2Distance(const TinyImage& a, const TinyImage& b);

}  // namespace chromocap
