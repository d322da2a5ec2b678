// Shared helpers of the core/vision tests: a portable PRNG and rendered-like glove shapes.
#pragma once

#include "chromocap/image.h"
#include "chromocap/tiny_image.h"
#include "chromocap/types.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <cstdint>

namespace chromocap::testing {

// SplitMix64: the same sequence on every architecture (the standard distributions are not
// specified bit for bit, so golden tests use only this).
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t state_;
};

inline void fillRect(Image<std::uint8_t>& img, int x0, int y0, int x1, int y1, std::uint8_t id) {
  for (int y = std::max(y0, 0); y < std::min(y1, img.height()); ++y) {
    for (int x = std::max(x0, 0); x < std::min(x1, img.width()); ++x) img.at(x, y) = id;
  }
}

// A bar of the given half-width from (ax, ay) to (bx, by) (a finger), drawn by distance test.
inline void fillBar(Image<std::uint8_t>& img, float ax, float ay, float bx, float by,
                    float halfWidth, std::uint8_t id) {
  const float dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  const int x0 = static_cast<int>(std::floor(std::min(ax, bx) - halfWidth));
  const int x1 = static_cast<int>(std::ceil(std::max(ax, bx) + halfWidth));
  const int y0 = static_cast<int>(std::floor(std::min(ay, by) - halfWidth));
  const int y1 = static_cast<int>(std::ceil(std::max(ay, by) + halfWidth));
  for (int y = std::max(y0, 0); y <= std::min(y1, img.height() - 1); ++y) {
    for (int x = std::max(x0, 0); x <= std::min(x1, img.width() - 1); ++x) {
      float t = ((static_cast<float>(x) - ax) * dx + (static_cast<float>(y) - ay) * dy) / len2;
      t = std::clamp(t, 0.0f, 1.0f);
      const float ex = static_cast<float>(x) - (ax + t * dx), ey = static_cast<float>(y) - (ay + t * dy);
      if (ex * ex + ey * ey <= halfWidth * halfWidth) img.at(x, y) = id;
    }
  }
}

// A rendered-like hand of size `s` (palm side, pixels) centred at the palm (cx, cy), rotated
// by `angle`: a palm square of four colours plus five finger bars (the thumb to the side);
// the first `extendedFingers` of index..little are long, the rest curled short.
inline void drawHand(Image<std::uint8_t>& img, float cx, float cy, float s, float angle,
                     int extendedFingers = 4, bool thumbOut = true) {
  const float c = std::cos(angle), sn = std::sin(angle);
  const auto at = [&](float u, float v) { return Vec2f(cx + c * u - sn * v, cy + sn * u + c * v); };
  // Palm as a filled rotated square of four quadrant colours.
  for (int q = 0; q < 4; ++q) {
    const float u = (q % 2 == 0 ? -0.25f : 0.25f) * s, v = (q < 2 ? -0.25f : 0.25f) * s;
    const Vec2f a = at(u, v - 0.25f * s), b = at(u, v + 0.25f * s);
    fillBar(img, a.x(), a.y(), b.x(), b.y(), 0.25f * s, static_cast<std::uint8_t>(1 + q));
  }
  for (int f = 0; f < 4; ++f) {  // index..little along -v
    const float u = (-0.375f + 0.25f * static_cast<float>(f)) * s;
    const float length = (f < extendedFingers ? 0.9f : 0.3f) * s;
    const Vec2f a = at(u, -0.5f * s), b = at(u, -0.5f * s - length);
    fillBar(img, a.x(), a.y(), b.x(), b.y(), 0.09f * s, static_cast<std::uint8_t>(5 + f));
  }
  const Vec2f a = at(-0.5f * s, 0.1f * s), b = at(-0.5f * s - (thumbOut ? 0.6f : 0.2f) * s, -0.2f * s);
  fillBar(img, a.x(), a.y(), b.x(), b.y(), 0.1f * s, 9);  // thumb
}

// Ten well separated glove colours for classifier tests (RGB, colour id = index + 1).
inline constexpr std::array<std::array<int, 3>, kColourCount> kTestPalette = {{
    {200, 30, 30},   {30, 170, 50},  {30, 50, 200},   {220, 210, 40}, {200, 40, 190},
    {40, 190, 200},  {235, 130, 25}, {110, 40, 150},  {235, 150, 195}, {150, 225, 120},
}};

}  // namespace chromocap::testing

namespace chromocap::testing {

// A random tiny image made of `shapes` rectangles and blobs of random colours (glove-like
// structure, so distances fall in every range), leaving some background.
inline TinyImage randomTiny(SplitMix& rng, int shapes) {
  TinyImage t;
  for (int s = 0; s < shapes; ++s) {
    const auto id = static_cast<std::uint8_t>(1 + rng.below(kColourCount));
    const int x0 = rng.below(kTinySize), y0 = rng.below(kTinySize);
    const int w = 1 + rng.below(12), h = 1 + rng.below(12);
    for (int y = y0; y < std::min(y0 + h, kTinySize); ++y) {
      for (int x = x0; x < std::min(x0 + w, kTinySize); ++x) t.at(x, y) = id;
    }
  }
  return t;
}

// Salt-and-pepper: each pixel an independent random id with probability `percent`/100.
inline TinyImage sparseTiny(SplitMix& rng, int percent) {
  TinyImage t;
  for (auto& id : t.ids) {
    if (rng.below(100) < percent) id = static_cast<std::uint8_t>(1 + rng.below(kColourCount));
  }
  return t;
}

}  // namespace chromocap::testing
