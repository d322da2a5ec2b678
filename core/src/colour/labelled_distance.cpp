// Labelled integer Felzenszwalb-Huttenlocher distance transform; contract in the header.
// The same exact-fraction envelope as core/src/vision/distance_field.cpp, carrying labels.
#include "chromocap/labelled_distance.h"

#include <algorithm>
#include <cassert>
#include <cstddef>

namespace chromocap {
namespace {

constexpr std::int32_t kFar = 1 << 20;  // no site in this column (beyond any real distance)

}  // namespace

LabelledDistanceTransform::LabelledDistanceTransform(int maxSide)
    : maxSide_(std::clamp(maxSide, 1, 180)),
      column_(static_cast<std::size_t>(maxSide_) * static_cast<std::size_t>(maxSide_)),
      columnLabel_(column_.size()),
      v_(static_cast<std::size_t>(maxSide_)),
      zNum_(static_cast<std::size_t>(maxSide_)),
      zDen_(static_cast<std::size_t>(maxSide_)) {}

bool LabelledDistanceTransform::compute(const std::uint8_t* sites, int width, int height,
                                        std::uint16_t* squared, std::uint8_t* labels) {
  assert(width > 0 && height > 0 && width <= maxSide_ && height <= maxSide_);
  const auto at = [width](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); };
  // Column pass: the nearest site in the same column, by a down and an up sweep.
  bool any = false;
  for (int x = 0; x < width; ++x) {
    std::int32_t last = -1;
    for (int y = 0; y < height; ++y) {
      if (sites[at(x, y)] != 0) last = y;
      column_[at(x, y)] = last < 0 ? kFar : y - last;
      columnLabel_[at(x, y)] = last < 0 ? 0 : sites[at(x, last)];
    }
    if (last < 0) continue;
    any = true;
    std::int32_t next = -1;
    for (int y = height - 1; y >= 0; --y) {
      if (sites[at(x, y)] != 0) next = y;
      std::int32_t& d = column_[at(x, y)];
      if (next >= 0 && next - y < d) {
        d = next - y;
        columnLabel_[at(x, y)] = sites[at(x, next)];
      }
      d *= d;
    }
  }
  if (!any) return false;
  // Row pass: the lower envelope of parabolas p -> g[q] + (p - q)^2 over the row's finite
  // samples; breakpoints z as exact fractions num / den (den > 0), compared by
  // cross-multiplication (|num| < 2^17, den < 2^9: int32 suffices).
  std::int32_t* v = v_.data();
  std::int32_t* zNum = zNum_.data();
  std::int32_t* zDen = zDen_.data();
  for (int y = 0; y < height; ++y) {
    const std::int32_t* g = column_.data() + at(0, y);
    const std::uint8_t* gl = columnLabel_.data() + at(0, y);
    int k = -1;
    for (int q = 0; q < width; ++q) {
      if (g[q] >= kFar) continue;
      std::int32_t num = 0, den = 1;
      while (k >= 0) {
        const std::int32_t p = v[k];
        num = (g[q] + q * q) - (g[p] + p * p);
        den = 2 * (q - p);
        if (k == 0 || num * zDen[k] > zNum[k] * den) break;
        --k;
      }
      ++k;
      v[k] = q;
      zNum[k] = num;
      zDen[k] = den;
    }
    std::uint16_t* outD = squared + at(0, y);
    std::uint8_t* outL = labels + at(0, y);
    if (k < 0) {  // no column of this row reaches a site: impossible once any site exists
      std::fill(outD, outD + width, kNoSite);
      std::fill(outL, outL + width, std::uint8_t{0});
      continue;
    }
    int j = 0;
    for (int p = 0; p < width; ++p) {
      while (j < k && zNum[j + 1] <= p * zDen[j + 1]) ++j;
      const std::int32_t q = v[j];
      outD[p] = static_cast<std::uint16_t>(g[q] + (p - q) * (p - q));
      outL[p] = gl[q];
    }
  }
  return true;
}

}  // namespace chromocap
