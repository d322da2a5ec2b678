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

// Per byte, zero where pixel mid[x + i] equals all eight of its neighbours (x >= 1, and
// x + 8 < width so that x + 8 is readable): the XOR of each shifted row with the centre row,
// ORed. Byte order does not matter: the same byte of each word is the same pixel.
inline std::uint64_t blockDifference(const std::uint8_t* up, const std::uint8_t* mid,
                                     const std::uint8_t* down, int x) {
  const std::uint64_t own = load8(mid + x);
  return (load8(mid + x - 1) ^ own) | (load8(mid + x + 1) ^ own) | (load8(up + x - 1) ^ own) |
         (load8(up + x) ^ own) | (load8(up + x + 1) ^ own) | (load8(down + x - 1) ^ own) |
         (load8(down + x) ^ own) | (load8(down + x + 1) ^ own);
}

// The rule for one pixel whose 3x3 is not known to be uniform: rows[firstRow..lastRow] vote
// (null rows are outside the map).
inline std::uint8_t majorityVote(const std::uint8_t* const* rows, int firstRow, int lastRow, int x,
                                 int width) {
  const std::uint8_t own = rows[1][x];
  const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, width - 1);
  const int voters = (lastRow - firstRow + 1) * (x1 - x0 + 1);
  int votes = 0;
  for (int r = firstRow; r <= lastRow; ++r) {
    for (int u = x0; u <= x1; ++u) votes += rows[r][u] == own ? 1 : 0;
  }
  if (3 * votes >= 2 * voters) return own;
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
  return 3 * candidateVotes >= 2 * voters ? candidate : own;
}

// `up` / `down` are null at the top / bottom edge of the map (those pixels do not vote). A
// pixel takes the id that holds at least two thirds of the votes, else keeps its own. Any
// such id holds a strict majority, so it is the centre's own id or the Boyer-Moore candidate:
// the common case (the centre wins) costs one count. Returns the non-background outputs.
//
// Interior pixels go eight at a time: one word test finds those whose 3x3 is uniform (most of
// a frame: background, patch interiors), which keep their own id; only the others are voted.
inline int majorityRow(const std::uint8_t* up, const std::uint8_t* mid, const std::uint8_t* down,
                       int width, std::uint8_t* dst) {
  const std::uint8_t* rows[3] = {up, mid, down};
  const int firstRow = up ? 0 : 1, lastRow = down ? 2 : 1;
  int glove = 0;
  const auto single = [&](int x) {
    const std::uint8_t result = majorityVote(rows, firstRow, lastRow, x, width);
    dst[x] = result;
    glove += result != 0 ? 1 : 0;
  };
  int x = 0;
  if (up && down) {
    if (width > 0) single(x++);
    for (; x + 8 < width; x += 8) {
      const std::uint64_t own = load8(mid + x);
      std::memcpy(dst + x, mid + x, 8);
      glove += nonZeroBytes(own);
      const std::uint64_t d = blockDifference(up, mid, down, x);
      if (d == 0) continue;
      std::uint8_t differs[8];
      std::memcpy(differs, &d, 8);
      for (int i = 0; i < 8; ++i) {
        if (differs[i] == 0) continue;
        const std::uint8_t result = majorityVote(rows, firstRow, lastRow, x + i, width);
        glove += (result != 0 ? 1 : 0) - (mid[x + i] != 0 ? 1 : 0);
        dst[x + i] = result;
      }
    }
  }
  for (; x < width; ++x) single(x);
  return glove;
}

}  // namespace chromocap::vision
