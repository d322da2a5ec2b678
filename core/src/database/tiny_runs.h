// The tiny id map as row runs (database_format.h, section 'tiny', format version 2).
//
// Why runs: a 40x40 map at 4 bits is 800 bytes, yet two thirds of it is background and a glove
// row is a handful of patches; row runs take ~210 bytes on average (measured on a 100k-entry
// database), which is what brings 100k entries under issue 3's 40 MB. They are also the
// natural input of the re-rank: a run is one range of a row, so d(candidate -> query) costs one
// prefix-sum difference per run and a colour's row mask is one OR per run
// (codes/colour_masks.h), with no per-pixel decode.
//
// Record = 40 rows, each either
//   0xFF                        an empty row, or
//   x0, n, run...               x0 = first glove column (0..39), n = span to the last glove
//                               column (1..40 - x0), then runs covering exactly n columns:
//                               one byte (id << 4) | (length - 1), id 0..10, length 1..16
//                               (id 0 = background between patches).
#pragma once

#include "chromocap/status.h"
#include "chromocap/tiny_image.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace chromocap::detail {

inline constexpr std::uint8_t kEmptyTinyRow = 0xFF;
inline constexpr int kMaxTinyRun = 16;
// Every row 2 bytes plus one run per column.
inline constexpr std::size_t kMaxTinyRunsRecord = kTinySize * (2 + kTinySize);

// Appends the canonical record of `tiny` (the shortest: maximal runs). The ids must be
// <= kColourCount (the writer checks).
void appendTinyRuns(const TinyImage& tiny, std::vector<std::byte>& out);

// Why a record is malformed, or empty when it is well formed and consumed exactly.
std::string tinyRunsProblem(std::span<const std::byte> record);

// Calls visit(y, x, length, id) for every run of glove pixels (id 1..kColourCount) in row
// order, skipping background. Memory-safe on any bytes: the walk stops at the first byte that
// does not fit the layout, so a corrupt record read without full verification decodes as its
// valid prefix plus background. This is the hot path of the re-rank, hence a header template.
template <typename Visit>
inline void forEachTinyRun(std::span<const std::byte> record, Visit&& visit) {
  const std::byte* p = record.data();
  const std::byte* const end = p + record.size();
  for (int y = 0; y < kTinySize && p < end; ++y) {
    const unsigned x0 = std::to_integer<unsigned>(*p++);
    if (x0 == kEmptyTinyRow) continue;
    if (x0 >= static_cast<unsigned>(kTinySize) || p == end) return;
    const unsigned span = std::to_integer<unsigned>(*p++);
    if (span == 0 || x0 + span > static_cast<unsigned>(kTinySize)) return;
    for (unsigned x = x0; x < x0 + span;) {
      if (p == end) return;
      const unsigned b = std::to_integer<unsigned>(*p++);
      const unsigned id = b >> 4, length = (b & 0xFu) + 1;
      if (id > static_cast<unsigned>(kColourCount) || x + length > x0 + span) return;
      if (id != kBackground) visit(y, static_cast<int>(x), static_cast<int>(length), static_cast<std::uint8_t>(id));
      x += length;
    }
  }
}

// The map a record describes (background where it has no run).
void decodeTinyRuns(std::span<const std::byte> record, TinyImage& out);

}  // namespace chromocap::detail
