// Integer Felzenszwalb-Huttenlocher distance transform (§4.2 D_xyz); contract in the header.
#include "chromocap/distance_field.h"

#include "vision/fixed_point.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

namespace chromocap {
namespace {

// Larger than any real squared distance in a tiny image (2 * 39^2) plus a parabola's rise,
// small enough that sums of two stay far from overflow.
constexpr std::int32_t kFar = 1 << 20;

// One pass of the 1-D lower envelope of parabolas p -> f[q] + (p - q)^2 over n samples,
// read with `stride` (rows or columns of a 40x40 grid), written back in place.
//
// The textbook version keeps the real abscissas z[k] where parabola v[k] starts to win. At
// integer p only, parabola q beats v (q > v) for p >= s(v, q) = ((f[q] + q^2) - (f[v] + v^2))
// / (2 (q - v)), so we keep z[k] = ceil(s) as an integer, the first sample where v[k] is on
// the envelope; q removes v[k] when ceil(s(v[k], q)) <= z[k]. The envelope is then exact at
// every sample, in integers. Samples with f >= kFar are never the minimum of a sample that
// has a finite one, so they are skipped, and a line with none stays kFar.
void envelope1d(std::int32_t* f, int stride) {
  std::array<int, kTinySize> v{};
  std::array<std::int32_t, kTinySize + 1> z{};
  std::array<std::int32_t, kTinySize> g{};
  int k = -1;
  for (int q = 0; q < kTinySize; ++q) {
    const std::int32_t fq = f[q * stride];
    g[static_cast<std::size_t>(q)] = fq;
    if (fq >= kFar) continue;
    std::int32_t s = 0;
    while (k >= 0) {
      const int p = v[static_cast<std::size_t>(k)];
      const std::int64_t num = (fq + q * q) - (g[static_cast<std::size_t>(p)] + p * p);
      s = static_cast<std::int32_t>(vision::ceilDiv(num, 2 * (q - p)));
      if (s > z[static_cast<std::size_t>(k)]) break;
      --k;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = k == 0 ? std::numeric_limits<std::int32_t>::min() : s;
  }
  if (k < 0) return;  // no finite sample: the line stays kFar
  z[static_cast<std::size_t>(k + 1)] = std::numeric_limits<std::int32_t>::max();
  int j = 0;
  for (int p = 0; p < kTinySize; ++p) {
    while (z[static_cast<std::size_t>(j + 1)] <= p) ++j;
    const int q = v[static_cast<std::size_t>(j)];
    f[p * stride] = g[static_cast<std::size_t>(q)] + (p - q) * (p - q);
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
    for (int i = 0; i < kTinyPixels; ++i) {
      work[static_cast<std::size_t>(i)] = image.ids[static_cast<std::size_t>(i)] == colour ? 0 : kFar;
    }
    for (int x = 0; x < kTinySize; ++x) envelope1d(work.data() + x, kTinySize);  // columns
    for (int y = 0; y < kTinySize; ++y) envelope1d(work.data() + y * kTinySize, 1);  // rows
    for (int i = 0; i < kTinyPixels; ++i) {
      field[i] = static_cast<std::uint16_t>(std::min(work[static_cast<std::size_t>(i)], kDistanceCapSquared));
    }
  }
}

}  // namespace chromocap
