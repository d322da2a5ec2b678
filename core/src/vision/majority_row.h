// One output row of the 3x3 two-thirds majority filter (denoiseIds' rule, colour_classifier.h)
// from three input rows, for the fused single-pass classifiers (private to core/vision).
#pragma once

#include <algorithm>
#include <cstdint>

namespace chromocap::vision {

// `up` / `down` are null at the top / bottom edge of the map (those pixels do not vote). A
// pixel takes the id that holds at least two thirds of the votes, else keeps its own. Any
// such id holds a strict majority, so it is the centre's own id or the Boyer-Moore candidate:
// the common case (the centre wins) costs one count. Returns the non-background outputs.
inline int majorityRow(const std::uint8_t* up, const std::uint8_t* mid, const std::uint8_t* down,
                       int width, std::uint8_t* dst) {
  const std::uint8_t* rows[3] = {up, mid, down};
  const int firstRow = up ? 0 : 1, lastRow = down ? 2 : 1;
  const int rowCount = lastRow - firstRow + 1;
  const bool full = rowCount == 3;
  int glove = 0;
  for (int x = 0; x < width; ++x) {
    const std::uint8_t own = mid[x];
    // Interior pixels of a uniform 3x3 (most of a frame: background, patch interiors).
    if (full && x > 0 && x + 1 < width && mid[x - 1] == own && mid[x + 1] == own &&
        up[x - 1] == own && up[x] == own && up[x + 1] == own && down[x - 1] == own &&
        down[x] == own && down[x + 1] == own) {
      dst[x] = own;
      glove += own != 0 ? 1 : 0;
      continue;
    }
    const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, width - 1);
    const int voters = rowCount * (x1 - x0 + 1);
    int votes = 0;
    for (int r = firstRow; r <= lastRow; ++r) {
      for (int u = x0; u <= x1; ++u) votes += rows[r][u] == own ? 1 : 0;
    }
    std::uint8_t result = own;
    if (3 * votes < 2 * voters) {
      std::uint8_t candidate = 0;
      int balance = 0;
      for (int r = firstRow; r <= lastRow; ++r) {
        for (int u = x0; u <= x1; ++u) {
          const std::uint8_t id = rows[r][u];
          if (balance == 0) candidate = id;
          balance += id == candidate ? 1 : -1;
        }
      }
      int candidateVotes = 0;
      for (int r = firstRow; r <= lastRow; ++r) {
        for (int u = x0; u <= x1; ++u) candidateVotes += rows[r][u] == candidate ? 1 : 0;
      }
      if (3 * candidateVotes >= 2 * voters) result = candidate;
    }
    dst[x] = result;
    glove += result != 0 ? 1 : 0;
  }
  return glove;
}

}  // namespace chromocap::vision
