// The exact re-rank representation of §4.2 (private to core).
//
// The re-rank computes tinyDistance(query, candidate) for a few hundred candidates. The
// brute-force path computes each candidate's full distance field (ten separable distance
// transforms, ~40-120 us): at 300 candidates that would dwarf the Hamming scan. We split the
// distance instead:
//  - d(candidate -> query) needs only the *query's* field, computed once per query and turned
//    into per-row prefix sums of Q8 costs for each colour (DivergenceTable): one subtraction
//    per run of the candidate's run-length record (database/tiny_runs.h), about 140 per
//    entry instead of 1600 pixel lookups. It is also a lower bound of the full distance, so
//    candidates are re-ranked in increasing order of it and the loop stops as soon as the
//    bound cannot beat the k-th best found (exact pruning).
//  - d(query -> candidate) uses both images as bit-parallel row masks (one 64-bit word per
//    row and colour, one OR per run of the record; the query's non-empty rows listed once per
//    query, MaskRows, so a candidate costs ~70 row steps rather than 400). Query pixels on a same-coloured
//    candidate pixel (squared distance 0), next to one (1: the mask dilated by a cross) or
//    diagonal to one (2: the four diagonal shifts) are counted a whole row at a time with
//    popcounts; in a good candidate that is most of them. Each remaining pixel finds its
//    nearest same-coloured pixel by scanning rows outwards, the nearest set bit of a row given
//    by a count of leading/trailing zeros, stopping once the row offset squared reaches the
//    best squared distance found. A colour the candidate lacks costs the cap without a scan.
//    The divergence gives up as soon as the candidate provably cannot enter the k best (each
//    pixel not yet counted costs at least 2 px: 3 is not a sum of two squares).
//    (Per-candidate distance fields or stored fields were the alternatives: the first is the
//    cost we are avoiding, the second 32 KB per entry.)
// Both halves give the exact capped squared distance that computeDistanceField() would, so
// the sum equals tinyDistance() bit for bit (tested against it).
#pragma once

#include "chromocap/distance_field.h"
#include "chromocap/tiny_image.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace chromocap::codes {

// Bit x of rows[z - 1][y] is set iff pixel (x, y) has colour z.
struct ColourMasks {
  std::array<std::array<std::uint64_t, kTinySize>, kColourCount> rows;
  std::uint32_t present = 0;  // bit z - 1: colour z occurs
  std::uint32_t pixels = 0;   // glove pixels
};

void buildColourMasks(const TinyImage& image, ColourMasks& out);
// The same masks straight from a run-length tiny record (database_format.h).
void buildColourMasks(std::span<const std::byte> tinyRecord, ColourMasks& out);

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
// tinyDivergence(a, field of b) exactly. The per-pixel reference of divergenceBetweenMasks.
std::uint32_t divergenceToMasks(const ColourPixels& a, const ColourMasks& b);

// The non-empty rows of one image's masks, the side whose pixels a divergence sums. The re-rank
// builds it once per query, so the per-candidate loop visits the ~70 rows (of 400 colour x row
// pairs) where the query has pixels, instead of all of them.
struct MaskRows {
  struct Row {
    std::uint64_t bits;
    std::uint16_t colour;  // 0-based: colour id - 1
    std::uint16_t y;
  };
  std::array<Row, kColourCount * kTinySize> rows;
  std::uint32_t count = 0;   // rows used
  std::uint32_t pixels = 0;  // glove pixels in all of them
};
void listRows(const ColourMasks& image, MaskRows& out);

// The same d(a -> b) with both images as masks, exact when it is <= limit; otherwise some
// value > limit, returned as soon as that is certain (the re-rank only needs to know that a
// candidate cannot enter the k best).
std::uint32_t divergenceBetweenMasks(const MaskRows& a, const ColourMasks& b,
                                     std::uint32_t limit = 0xFFFFFFFFu - 1);
// Convenience for tests: lists a's rows first.
std::uint32_t divergenceBetweenMasks(const ColourMasks& a, const ColourMasks& b,
                                     std::uint32_t limit = 0xFFFFFFFFu - 1);

// d(candidate -> query) straight from a candidate's run-length tiny record: the query's field
// turned once per query into prefix sums of Q8 costs, so a run of `length` pixels from column
// x costs prefix[x + length] - prefix[x] and the per-candidate loop never touches a pixel.
struct DivergenceTable {
  static constexpr std::size_t kRow = kTinySize + 1;
  // [(colour - 1) * 40 + y][x]: sum of sqrtQ8(squared distance) over columns 0..x-1.
  std::array<std::uint32_t, kColourCount * kTinySize * kRow> prefix;
};
void buildDivergenceTable(const TinyDistanceField& queryField, DivergenceTable& out);
// Equals tinyDivergence(DatabaseView::tinyImage of the record, queryField) exactly, also for a
// malformed record (the same valid prefix is read).
std::uint32_t divergenceFromRuns(std::span<const std::byte> tinyRecord, const DivergenceTable& table);

}  // namespace chromocap::codes
