// The exact re-rank representation of §4.2 (private to core).
//
// The re-rank computes tinyDistance(query, candidate) for a few hundred candidates. The
// brute-force path computes each candidate's full distance field (ten separable distance
// transforms, ~40-120 us): at 300 candidates that would dwarf the Hamming scan. We split the
// distance instead:
//  - d(candidate -> query) needs only the *query's* field, computed once per query
//    (tinyDivergence): one table lookup per candidate pixel. It is also a lower bound of the
//    full distance, so candidates are re-ranked in increasing order of it and the loop stops
//    as soon as the bound cannot beat the k-th best found (exact pruning).
//  - d(query -> candidate) uses the candidate as bit-parallel row masks (one 64-bit word per
//    row and colour, built in one pass over its pixels). For each query pixel the nearest
//    same-coloured candidate pixel is found by scanning rows outwards from the pixel's row,
//    the nearest set bit of a row found with a count of leading/trailing zeros, and stopping
//    once the row offset squared reaches the best squared distance found. Most query pixels
//    of a good candidate lie on or next to a same-coloured pixel, so that is one to three
//    rows; a colour the candidate lacks costs the cap without a scan.
// Both halves give the exact capped squared distance that computeDistanceField() would, so
// the sum equals tinyDistance() bit for bit (tested against it).
#pragma once

#include "chromocap/tiny_image.h"

#include <array>
#include <cstdint>

namespace chromocap::codes {

// Bit x of rows[z - 1][y] is set iff pixel (x, y) has colour z.
struct ColourMasks {
  std::array<std::array<std::uint64_t, kTinySize>, kColourCount> rows;
  std::uint32_t present = 0;  // bit z - 1: colour z occurs
};

void buildColourMasks(const TinyImage& image, ColourMasks& out);

// An image's glove pixels (y * 40 + x) grouped by colour: colour z owns
// pixel[start[z - 1] .. start[z] - 1].
struct ColourPixels {
  std::array<std::uint16_t, kTinyPixels> pixel;
  std::array<std::uint16_t, kColourCount + 1> start;
  std::uint32_t count() const { return start[kColourCount]; }
};

void groupPixels(const TinyImage& image, ColourPixels& out);

// min(squared distance from (x, y) to the nearest set bit of rows, kDistanceCapSquared).
std::uint32_t cappedSquaredDistance(const std::array<std::uint64_t, kTinySize>& rows, int x, int y);

// d(a -> b) of tiny_distance.h with a given by its pixels and b by its masks; equals
// tinyDivergence(a, field of b) exactly.
std::uint32_t divergenceToMasks(const ColourPixels& a, const ColourMasks& b);

}  // namespace chromocap::codes
