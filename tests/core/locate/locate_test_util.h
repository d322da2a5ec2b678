// Synthetic frames for the core/locate tests: a glove-like blob of saturated patches, plain and
// textured backgrounds, single-colour and striped distractors. Integer arithmetic only, so the
// frames are identical on every architecture (the golden test depends on it).
#pragma once

#include "chromocap/image.h"
#include "../vision/vision_test_util.h"  // SplitMix, the portable PRNG of the golden tests

#include <algorithm>
#include <array>
#include <cstdint>

namespace chromocap::testing {

using Rgb = std::array<std::uint8_t, 3>;

// The default glove's ten printed colours (deploy/garments/glove20.garment).
inline constexpr std::array<Rgb, 10> kGlovePalette = {{{230, 0, 0}, {230, 115, 0}, {230, 230, 0}, {76, 230, 0},
                                                       {0, 230, 77}, {0, 230, 230}, {0, 115, 230}, {0, 0, 230},
                                                       {153, 0, 230}, {230, 0, 153}}};

inline void fillRect(RgbImage& img, int x0, int y0, int x1, int y1, const Rgb& c) {
  for (int y = std::max(y0, 0); y < std::min(y1, img.height()); ++y) {
    for (int x = std::max(x0, 0); x < std::min(x1, img.width()); ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
    }
  }
}

// +-amplitude of uniform noise on every channel (sensor noise), clipped.
inline void addNoise(RgbImage& img, SplitMix& rng, int amplitude) {
  std::uint8_t* p = img.data();
  for (std::size_t i = 0; i < static_cast<std::size_t>(img.width()) * img.height() * 3; ++i) {
    p[i] = static_cast<std::uint8_t>(std::clamp(p[i] + rng.below(2 * amplitude + 1) - amplitude, 0, 255));
  }
}

inline RgbImage plainFrame(int w, int h, const Rgb& c = {128, 118, 104}) {
  RgbImage img(w, h);
  fillRect(img, 0, 0, w, h, c);
  return img;
}

// Many overlapping low-saturation rectangles of varied brightness (an office desk).
inline RgbImage texturedFrame(int w, int h, SplitMix& rng) {
  RgbImage img = plainFrame(w, h);
  for (int i = 0; i < 120; ++i) {
    const int x = rng.below(w), y = rng.below(h), sw = 10 + rng.below(w / 4), sh = 10 + rng.below(h / 4);
    const int v = 30 + rng.below(200), tint = rng.below(21) - 10;
    const Rgb c{static_cast<std::uint8_t>(std::clamp(v + tint, 0, 255)), static_cast<std::uint8_t>(v),
                static_cast<std::uint8_t>(std::clamp(v - tint, 0, 255))};
    fillRect(img, x, y, x + sw, y + sh, c);
  }
  return img;
}

// A glove-like blob of side `s` centred at (cx, cy): a palm of 3 x 3 patches and four finger
// bars of two patches above it, the patches in the ten glove colours. Returns its bounding
// box.
inline ImageRegion drawGlove(RgbImage& img, int cx, int cy, int s, SplitMix& rng) {
  const int palm = s * 3 / 5, p = palm / 3;
  const int x0 = cx - palm / 2, y0 = cy + s / 2 - palm;
  int colour = rng.below(10);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      fillRect(img, x0 + i * p, y0 + j * p, x0 + (i + 1) * p, y0 + (j + 1) * p, kGlovePalette[static_cast<std::size_t>(colour)]);
      colour = (colour + 3) % 10;
    }
  }
  const int fw = palm / 4, fl = s - palm;
  for (int f = 0; f < 4; ++f) {
    const int fx = x0 + f * fw + fw / 6, fx1 = x0 + (f + 1) * fw - fw / 6;
    fillRect(img, fx, y0 - fl, fx1, y0 - fl / 2, kGlovePalette[static_cast<std::size_t>(colour)]);
    colour = (colour + 7) % 10;
    fillRect(img, fx, y0 - fl / 2, fx1, y0, kGlovePalette[static_cast<std::size_t>(colour)]);
    colour = (colour + 3) % 10;
  }
  return {x0, y0 - fl, x0 + palm, y0 + palm};
}

// `stripes` vertical stripes alternating between two colours.
inline void drawStripes(RgbImage& img, int x0, int y0, int w, int h, int stripes, const Rgb& a, const Rgb& b) {
  for (int k = 0; k < stripes; ++k) {
    fillRect(img, x0 + k * w / stripes, y0, x0 + (k + 1) * w / stripes, y0 + h, k % 2 == 0 ? a : b);
  }
}

}  // namespace chromocap::testing
