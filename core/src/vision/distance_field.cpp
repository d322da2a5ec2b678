// Integer Felzenszwalb-Huttenlocher distance transform (§4.2 D_xyz); contract in the header.
#include "chromocap/distance_field.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace chromocap {
namespace {

// Larger than any real squared distance in a tiny image (2 * 39^2) plus a parabola's rise,
// small enough that sums of two stay far from overflow.
constexpr std::int32_t kFar = 1 << 20;

// The second, horizontal pass: the 1-D lower envelope of parabolas p -> f[q] + (p - q)^2 over kTinySize
// samples read with `stride` (a row of the grid here), written back in place.
//
// Textbook Felzenszwalb-Huttenlocher, kept exact in integers: parabola q (> v) is below v
// for p > s(v, q) = ((f[q] + q^2) - (f[v] + v^2)) / (2 (q - v)). The abscissas z[k] where
// v[k] joins the envelope are kept as fractions num / den with den > 0, so "s <= z[k]"
// and "z <= p" become cross-multiplications: no division, no rounding, and int32 suffices
// (|num| <= 2 * 2 * 39^2 + 2 * 39^2, den <= 78). Samples with f >= kFar (no pixel of the
// colour in that column) are skipped: they never win where a finite sample exists, and a
// line without one stays kFar.
void envelope1d(std::int32_t* f, int stride) {
  std::array<std::int32_t, kTinySize> g{}, v{}, zNum{}, zDen{};
  int k = -1;
  for (int q = 0; q < kTinySize; ++q) {
    const std::int32_t fq = f[q * stride];
    g[static_cast<std::size_t>(q)] = fq;
    if (fq >= kFar) continue;
    std::int32_t num = 0, den = 1;
    while (k >= 0) {
      const std::int32_t p = v[static_cast<std::size_t>(k)];
      num = (fq + q * q) - (g[static_cast<std::size_t>(p)] + p * p);
      den = 2 * (q - p);
      // Pop v[k] when q overtakes it no later than v[k] joined (k = 0 joined at -infinity).
      if (k == 0 || num * zDen[static_cast<std::size_t>(k)] > zNum[static_cast<std::size_t>(k)] * den) break;
      --k;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    zNum[static_cast<std::size_t>(k)] = num;
    zDen[static_cast<std::size_t>(k)] = den;
  }
  if (k < 0) return;
  int j = 0;
  for (int p = 0; p < kTinySize; ++p) {
    // Advance while the next parabola has joined at or before p: z[j + 1] <= p.
    while (j < k && zNum[static_cast<std::size_t>(j + 1)] <= p * zDen[static_cast<std::size_t>(j + 1)]) ++j;
    const std::int32_t q = v[static_cast<std::size_t>(j)];
    f[p * stride] = g[static_cast<std::size_t>(q)] + (p - q) * (p - q);
  }
}

// The first, vertical pass: for binary input the envelope reduces to the distance to the
// nearest pixel of the colour in the same column (two sweeps), squared; kFar when none.
void columnDistances(const TinyImage& image, std::uint8_t colour,
                     std::array<std::int32_t, kTinyPixels>& work) {
  constexpr std::int32_t kNone = 2 * kTinySize;  // farther than any in-column distance
  for (int x = 0; x < kTinySize; ++x) {
    std::int32_t d = kNone;
    for (int y = 0; y < kTinySize; ++y) {
      d = image.at(x, y) == colour ? 0 : std::min(d + 1, kNone);
      work[static_cast<std::size_t>(y * kTinySize + x)] = d;
    }
    d = kNone;
    for (int y = kTinySize - 1; y >= 0; --y) {
      std::int32_t& w = work[static_cast<std::size_t>(y * kTinySize + x)];
      d = w == 0 ? 0 : std::min(d + 1, kNone);
      const std::int32_t nearest = std::min(w, d);
      w = nearest >= kTinySize ? kFar : nearest * nearest;
    }
  }
}

}  // namespace

void computeDistanceField(const TinyImage& image, TinyDistanceField& out) {
  std::array<bool, kColourCount + 1> present{};
  for (const std::uint8_t id : image.ids) present[id <= kColourCount ? id : 0] = true;
  std::array<std::int32_t, kTinyPixels> work{};
  for (int colour = 1; colour <= kColourCount; ++colour) {
    std::uint16_t* field = out.squared.data() + static_cast<std::ptrdiff_t>(colour - 1) * kTinyPixels;
    if (!present[static_cast<std::size_t>(colour)]) {
      std::fill(field, field + kTinyPixels, static_cast<std::uint16_t>(kDistanceCapSquared));
      continue;
    }
    columnDistances(image, static_cast<std::uint8_t>(colour), work);
    for (int y = 0; y < kTinySize; ++y) envelope1d(work.data() + y * kTinySize, 1);  // rows
    for (int i = 0; i < kTinyPixels; ++i) {
      field[i] = static_cast<std::uint16_t>(std::min(work[static_cast<std::size_t>(i)], kDistanceCapSquared));
    }
  }
}

}  // namespace chromocap
