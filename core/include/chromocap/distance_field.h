// Per-colour distance fields of a tiny image (§4.1.3, §4.2 features D_xyz).
//
// For each colour z and tiny pixel (x, y): the squared Euclidean distance to the nearest pixel
// of colour z, exact in integers, capped at kDistanceCapSquared. The Hausdorff-like distance
// (tiny_distance.h) reads it, and the learned codes of §4.2 threshold it (D_xyz).
#pragma once

#include "chromocap/tiny_image.h"
#include "chromocap/types.h"

#include <array>
#include <cstdint>

namespace chromocap {

// The cap, in tiny pixels. A pixel farther than this from any same-coloured pixel of the
// other image, or whose colour the other image lacks, costs the cap: a bounded, large
// penalty (half the tiny image). The thesis has no cap, so an absent colour would cost
// "infinity"; capping every distance, not just absent colours, keeps the cost monotone in
// distance (an absent colour is never cheaper than a present but distant one) and makes the
// distance robust to a few stray pixels, like the average in §4.1.3.
inline constexpr int kDistanceCap = 20;
inline constexpr int kDistanceCapSquared = kDistanceCap * kDistanceCap;

struct TinyDistanceField {
  // squared[(z - 1) * kTinyPixels + y * kTinySize + x] for colour id z = 1..kColourCount.
  std::array<std::uint16_t, kColourCount * kTinyPixels> squared;

  std::uint16_t at(int colourId, int x, int y) const {
    return squared[static_cast<std::size_t>((colourId - 1) * kTinyPixels + y * kTinySize + x)];
  }
};

// Felzenszwalb-Huttenlocher separable squared-distance transform in integer arithmetic:
// exact, bit-identical everywhere, no allocation. About 10k integer operations per colour
// present (an absent colour is filled with the cap): 0.12 ms for all ten colours on the
// loaded development machine, -O2.
void computeDistanceField(const TinyImage& image, TinyDistanceField& out);

}  // namespace chromocap
