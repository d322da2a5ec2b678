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

// std::popcount is a libgcc call on baseline x86-64 (POPCNT arrived with x86-64-v2, which the
// core does not assume); an inline SWAR count is a third of its instructions. ARM compilers
// emit cnt / vcnt for std::popcount.
inline int popcount64(std::uint64_t v) {
#if (defined(__x86_64__) || defined(__i386__)) && !defined(__POPCNT__)
  v = v - ((v >> 1) & 0x5555555555555555ull);
  v = (v & 0x3333333333333333ull) + ((v >> 2) & 0x3333333333333333ull);
  v = (v + (v >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return static_cast<int>((v * 0x0101010101010101ull) >> 56);
#else
  return std::popcount(v);
#endif
}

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

void listRows(const ColourMasks& image, MaskRows& out) {
  std::uint32_t n = 0;
  for (int z = 0; z < kColourCount; ++z) {
    if (!(image.present & (1u << z))) continue;
    for (int y = 0; y < kTinySize; ++y)
      if (const std::uint64_t bits = image.rows[static_cast<std::size_t>(z)][static_cast<std::size_t>(y)])
        out.rows[n++] = {bits, static_cast<std::uint16_t>(z), static_cast<std::uint16_t>(y)};
  }
  out.count = n;
  out.pixels = image.pixels;
}

std::uint32_t divergenceBetweenMasks(const MaskRows& a, const ColourMasks& b, std::uint32_t limit) {
  const std::uint32_t count = a.pixels;
  if (count == 0) return 0;
  const std::uint32_t one = sqrtQ8(1), diagonal = sqrtQ8(2), cap = sqrtQ8(kDistanceCapSquared);
  // Any pixel not within squared distance 2 is at least 4 away (3 is not a sum of two squares).
  const std::uint32_t farMin = sqrtQ8(4);
  auto exceeds = [&](std::uint32_t lowerSum) { return (lowerSum + count / 2) / count > limit; };
  // Pass 1, a row at a time: squared distances 0, 1 and 2 by popcounts, colours b lacks at the
  // cap; what is left is kept per row for pass 2.
  std::array<std::uint64_t, kColourCount * kTinySize> far;
  std::uint32_t sum = 0, farCount = 0;
  for (std::uint32_t r = 0; r < a.count; ++r) {
    const MaskRows::Row& row = a.rows[r];
    const std::uint64_t q = row.bits;
    if (!(b.present & (1u << row.colour))) {
      sum += static_cast<std::uint32_t>(popcount64(q)) * cap;
      far[r] = 0;
      continue;
    }
    const auto& rb = b.rows[row.colour];
    const int y = row.y;
    const std::uint64_t e = rb[static_cast<std::size_t>(y)];
    std::uint64_t rest = q & ~e;  // squared distance 0 is free
    const std::uint64_t up = y > 0 ? rb[static_cast<std::size_t>(y - 1)] : 0;
    const std::uint64_t down = y + 1 < kTinySize ? rb[static_cast<std::size_t>(y + 1)] : 0;
    // Bits shifted past column 39 never meet a pixel of a, so they need no masking.
    const std::uint64_t at1 = rest & ((e << 1) | (e >> 1) | up | down);
    rest &= ~at1;
    const std::uint64_t at2 = rest & ((up << 1) | (up >> 1) | (down << 1) | (down >> 1));
    rest &= ~at2;
    sum += static_cast<std::uint32_t>(popcount64(at1)) * one + static_cast<std::uint32_t>(popcount64(at2)) * diagonal;
    far[r] = rest;
    farCount += static_cast<std::uint32_t>(popcount64(rest));
  }
  if (exceeds(sum + farCount * farMin)) return limit + 1;
  // Pass 2: each far pixel's exact distance, giving up once the result must exceed limit.
  for (std::uint32_t r = 0; r < a.count && farCount > 0; ++r) {
    std::uint64_t rest = far[r];
    if (!rest) continue;
    const auto& rb = b.rows[a.rows[r].colour];
    const int y = a.rows[r].y;
    for (; rest; rest &= rest - 1, --farCount)
      sum += sqrtQ8(static_cast<std::uint16_t>(cappedSquaredDistance(rb, std::countr_zero(rest), y)));
    if (exceeds(sum + farCount * farMin)) return limit + 1;
  }
  return (sum + count / 2) / count;
}

std::uint32_t divergenceBetweenMasks(const ColourMasks& a, const ColourMasks& b, std::uint32_t limit) {
  MaskRows rows;
  listRows(a, rows);
  return divergenceBetweenMasks(rows, b, limit);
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
