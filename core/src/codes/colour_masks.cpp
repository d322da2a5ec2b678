// Bit-parallel exact divergence; the representation and why it was chosen: colour_masks.h.
#include "codes/colour_masks.h"

#include "chromocap/distance_field.h"
#include "chromocap/tiny_distance.h"
#include "database/tiny_runs.h"

#include <algorithm>
#include <bit>

namespace chromocap::codes {

void buildColourMasks(const TinyImage& image, ColourMasks& out) {
  for (auto& colour : out.rows) colour.fill(0);
  std::uint32_t present = 0, pixels = 0;
  for (int y = 0; y < kTinySize; ++y) {
    for (int x = 0; x < kTinySize; ++x) {
      const std::uint8_t id = image.at(x, y);
      if (id == kBackground || id > kColourCount) continue;
      out.rows[id - 1u][static_cast<std::size_t>(y)] |= std::uint64_t{1} << x;
      present |= 1u << (id - 1u);
      ++pixels;
    }
  }
  out.present = present;
  out.pixels = pixels;
}

void buildColourMasks(std::span<const std::byte> tinyRecord, ColourMasks& out) {
  for (auto& colour : out.rows) colour.fill(0);
  std::uint32_t present = 0, pixels = 0;
  detail::forEachTinyRun(tinyRecord, [&](int y, int x, int length, std::uint8_t id) {
    out.rows[id - 1u][static_cast<std::size_t>(y)] |= ((std::uint64_t{1} << length) - 1) << x;
    present |= 1u << (id - 1u);
    pixels += static_cast<std::uint32_t>(length);
  });
  out.present = present;
  out.pixels = pixels;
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

std::uint32_t divergenceBetweenMasks(const ColourMasks& a, const ColourMasks& b, std::uint32_t limit) {
  const std::uint32_t count = a.pixels;
  if (count == 0) return 0;
  const std::uint32_t one = sqrtQ8(1), diagonal = sqrtQ8(2), cap = sqrtQ8(kDistanceCapSquared);
  // Any pixel not within squared distance 2 is at least 4 away (3 is not a sum of two squares).
  const std::uint32_t farMin = sqrtQ8(4);
  auto exceeds = [&](std::uint32_t lowerSum) { return (lowerSum + count / 2) / count > limit; };
  // Pass 1, a row at a time: squared distances 0, 1 and 2 by popcounts, absent colours at the
  // cap; the rest is left in `far` for pass 2.
  std::array<std::array<std::uint64_t, kTinySize>, kColourCount> far;
  std::uint32_t sum = 0, farCount = 0;
  for (int z = 0; z < kColourCount; ++z) {
    const auto& ra = a.rows[static_cast<std::size_t>(z)];
    const auto& rb = b.rows[static_cast<std::size_t>(z)];
    auto& rf = far[static_cast<std::size_t>(z)];
    const bool present = (a.present & (1u << z)) != 0, inB = (b.present & (1u << z)) != 0;
    for (int y = 0; y < kTinySize; ++y) {
      const std::uint64_t q = present ? ra[static_cast<std::size_t>(y)] : 0;
      if (!inB) {
        sum += static_cast<std::uint32_t>(std::popcount(q)) * cap;
        rf[static_cast<std::size_t>(y)] = 0;
        continue;
      }
      const std::uint64_t e = rb[static_cast<std::size_t>(y)];
      std::uint64_t rest = q & ~e;  // squared distance 0 is free
      const std::uint64_t up = y > 0 ? rb[static_cast<std::size_t>(y - 1)] : 0;
      const std::uint64_t down = y + 1 < kTinySize ? rb[static_cast<std::size_t>(y + 1)] : 0;
      // Bits shifted past column 39 never meet a pixel of a, so they need no masking.
      const std::uint64_t at1 = rest & ((e << 1) | (e >> 1) | up | down);
      rest &= ~at1;
      const std::uint64_t at2 = rest & ((up << 1) | (up >> 1) | (down << 1) | (down >> 1));
      rest &= ~at2;
      sum += static_cast<std::uint32_t>(std::popcount(at1)) * one +
             static_cast<std::uint32_t>(std::popcount(at2)) * diagonal;
      rf[static_cast<std::size_t>(y)] = rest;
      farCount += static_cast<std::uint32_t>(std::popcount(rest));
    }
  }
  if (exceeds(sum + farCount * farMin)) return limit + 1;
  // Pass 2: each far pixel's exact distance, giving up once the result must exceed limit.
  for (int z = 0; z < kColourCount && farCount > 0; ++z) {
    const auto& rb = b.rows[static_cast<std::size_t>(z)];
    for (int y = 0; y < kTinySize; ++y) {
      std::uint64_t rest = far[static_cast<std::size_t>(z)][static_cast<std::size_t>(y)];
      if (!rest) continue;
      for (; rest; rest &= rest - 1, --farCount)
        sum += sqrtQ8(static_cast<std::uint16_t>(cappedSquaredDistance(rb, std::countr_zero(rest), y)));
      if (exceeds(sum + farCount * farMin)) return limit + 1;
    }
  }
  return (sum + count / 2) / count;
}

void buildDivergenceTable(const TinyDistanceField& queryField, DivergenceTable& out) {
  for (int z = 0; z < kColourCount; ++z)
    for (int y = 0; y < kTinySize; ++y) {
      std::uint32_t* row = out.prefix.data() + static_cast<std::size_t>(z * kTinySize + y) * DivergenceTable::kRow;
      const std::uint16_t* squared = queryField.squared.data() + z * kTinyPixels + y * kTinySize;
      row[0] = 0;
      for (int x = 0; x < kTinySize; ++x) row[x + 1] = row[x] + sqrtQ8(squared[x]);
    }
}

std::uint32_t divergenceFromRuns(std::span<const std::byte> tinyRecord, const DivergenceTable& table) {
  std::uint32_t sum = 0, count = 0;
  detail::forEachTinyRun(tinyRecord, [&](int y, int x, int length, std::uint8_t id) {
    const std::uint32_t* row =
        table.prefix.data() + static_cast<std::size_t>((id - 1) * kTinySize + y) * DivergenceTable::kRow;
    sum += row[x + length] - row[x];
    count += static_cast<std::uint32_t>(length);
  });
  return count == 0 ? 0u : (sum + count / 2) / count;
}

}  // namespace chromocap::codes
