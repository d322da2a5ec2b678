// One output row of the 3x3 two-thirds majority filter (denoiseIds' rule, colour_classifier.h)
// from three input rows, for the fused single-pass classifiers (private to core/vision).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace chromocap::vision {

// Eight bytes as one word (any alignment; memcpy compiles to one load).
inline std::uint64_t load8(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// The number of non-zero bytes of a word.
inline int nonZeroBytes(std::uint64_t v) {
  constexpr std::uint64_t kLow = 0x0101010101010101ull;
  v |= v >> 4;
  v |= v >> 2;
  v |= v >> 1;
  return static_cast<int>(((v & kLow) * kLow) >> 56);
}

// Whether the eight pixels mid[x..x+7] each equal all eight of their neighbours (x >= 1, and
// x + 8 < width so that x + 8 is readable): every byte of the XOR of each shifted row with the
// centre row is zero. Byte-order independent: the same byte of each word is the same pixel.
inline bool uniformBlock(const std::uint8_t* up, const std::uint8_t* mid, const std::uint8_t* down,
                         int x) {
  const std::uint64_t own = load8(mid + x);
  const std::uint64_t d = (load8(mid + x - 1) ^ own) | (load8(mid + x + 1) ^ own) |
                          (load8(up + x - 1) ^ own) | (load8(up + x) ^ own) |
                          (load8(up + x + 1) ^ own) | (load8(down + x - 1) ^ own) |
                          (load8(down + x) ^ own) | (load8(down + x + 1) ^ own);
  return d == 0;
}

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
  // Eight interior pixels at a time whose 3x3 neighbourhoods are uniform (exact: they keep
  // their own ids, as the per-pixel test below would decide). After a block that is not, the
  // next eight pixels go one by one (a block test that fails costs as much as eight pixels).
  int blockFrom = full ? 1 : width;
  for (int x = 0; x < width; ++x) {
    while (x >= blockFrom && x + 8 < width) {
      if (!uniformBlock(up, mid, down, x)) {
        blockFrom = x + 8;
        break;
      }
      std::memcpy(dst + x, mid + x, 8);
      glove += nonZeroBytes(load8(mid + x));
      x += 8;  // still < width - 1
    }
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
