// Bit-parallel exact divergence; the representation and why it was chosen: colour_masks.h.
#include "codes/colour_masks.h"

#include "chromocap/distance_field.h"
#include "chromocap/tiny_distance.h"

#include <algorithm>
#include <bit>

namespace chromocap::codes {

void buildColourMasks(const TinyImage& image, ColourMasks& out) {
  for (auto& colour : out.rows) colour.fill(0);
  std::uint32_t present = 0;
  for (int y = 0; y < kTinySize; ++y) {
    for (int x = 0; x < kTinySize; ++x) {
      const std::uint8_t id = image.at(x, y);
      if (id == kBackground || id > kColourCount) continue;
      out.rows[id - 1u][static_cast<std::size_t>(y)] |= std::uint64_t{1} << x;
      present |= 1u << (id - 1u);
    }
  }
  out.present = present;
}

void groupPixels(const TinyImage& image, ColourPixels& out) {
  std::array<std::uint16_t, kColourCount + 1> count{};
  for (std::uint8_t id : image.ids)
    if (id != kBackground && id <= kColourCount) ++count[id];
  out.start[0] = 0;
  for (int z = 1; z <= kColourCount; ++z)
    out.start[static_cast<std::size_t>(z)] =
        static_cast<std::uint16_t>(out.start[static_cast<std::size_t>(z - 1)] + count[static_cast<std::size_t>(z)]);
  std::array<std::uint16_t, kColourCount + 1> next{};
  std::copy(out.start.begin(), out.start.end() - 1, next.begin() + 1);  // next[z] = start[z - 1]
  for (int i = 0; i < kTinyPixels; ++i) {
    const std::uint8_t id = image.ids[static_cast<std::size_t>(i)];
    if (id == kBackground || id > kColourCount) continue;
    out.pixel[next[id]++] = static_cast<std::uint16_t>(i);
  }
}

namespace {

// Distance from column x to the nearest set bit of a row, or kTinySize (farther than the cap
// allows) when the row is empty.
int horizontalDistance(std::uint64_t row, int x) {
  const std::uint64_t right = row >> x;                 // bit 0 = column x
  const std::uint64_t left = row << (63 - x);           // bit 63 = column x
  const int r = right ? std::countr_zero(right) : kTinySize;
  const int l = left ? std::countl_zero(left) : kTinySize;
  return std::min(r, l);
}

}  // namespace

std::uint32_t cappedSquaredDistance(const std::array<std::uint64_t, kTinySize>& rows, int x, int y) {
  int best = kDistanceCapSquared;
  for (int dy = 0; dy * dy < best; ++dy) {
    if (y - dy >= 0) {
      const int h = horizontalDistance(rows[static_cast<std::size_t>(y - dy)], x);
      best = std::min(best, dy * dy + h * h);
    }
    if (dy != 0 && y + dy < kTinySize) {
      const int h = horizontalDistance(rows[static_cast<std::size_t>(y + dy)], x);
      best = std::min(best, dy * dy + h * h);
    }
    if (y - dy < 0 && y + dy >= kTinySize) break;
  }
  return static_cast<std::uint32_t>(best);
}

std::uint32_t divergenceToMasks(const ColourPixels& a, const ColourMasks& b) {
  // Same rounding as tinyDivergence: per-pixel Q8 from the table, mean rounded to nearest.
  std::uint32_t sum = 0;
  const std::uint32_t count = a.count();
  for (int z = 1; z <= kColourCount; ++z) {
    const std::uint32_t begin = a.start[static_cast<std::size_t>(z - 1)];
    const std::uint32_t end = a.start[static_cast<std::size_t>(z)];
    if (begin == end) continue;
    if (!(b.present & (1u << (z - 1)))) {
      sum += (end - begin) * sqrtQ8(kDistanceCapSquared);
      continue;
    }
    const auto& rows = b.rows[static_cast<std::size_t>(z - 1)];
    for (std::uint32_t i = begin; i < end; ++i) {
      const int p = a.pixel[i];
      sum += sqrtQ8(static_cast<std::uint16_t>(cappedSquaredDistance(rows, p % kTinySize, p / kTinySize)));
    }
  }
  return count == 0 ? 0u : (sum + count / 2) / count;
}

}  // namespace chromocap::codes
