// Crop-and-resample to the tiny image; contract in tiny_normalise.h.
#include "chromocap/tiny_normalise.h"

#include "vision/fixed_point.h"

#include <array>
#include <cassert>
#include <cstdint>

namespace chromocap {
namespace {

using vision::ceilDiv;
using vision::floorDiv;
using vision::toFixed;

constexpr int kQ = 16;
constexpr std::int64_t kOne = std::int64_t{1} << kQ;

// First source pixel of each tiny cell along one axis (cell i = [first[i], first[i + 1])),
// each cell at least one pixel wide. May lie outside the image.
struct CellBounds {
  std::array<int, kTinySize> begin{};
  std::array<int, kTinySize> end{};
};

CellBounds cellBounds(float centre, float halfSize) {
  const std::int64_t c = toFixed(centre, kQ);
  const std::int64_t h = toFixed(halfSize, kQ);
  const std::int64_t left = c - h;
  // Cell i spans [left + 2h i / 40, left + 2h (i + 1) / 40) in Q16 pixels (floored once).
  const auto edge = [&](std::int64_t i) { return left + floorDiv(2 * h * i, kTinySize); };
  CellBounds b;
  for (int i = 0; i < kTinySize; ++i) {
    // Pixel x is in the cell when its centre x * kOne lies in [edge(i), edge(i + 1)).
    const std::int64_t first = ceilDiv(edge(i), kOne);
    const std::int64_t last = ceilDiv(edge(i + 1), kOne);
    if (last > first) {
      b.begin[static_cast<std::size_t>(i)] = static_cast<int>(first);
      b.end[static_cast<std::size_t>(i)] = static_cast<int>(last);
    } else {  // narrower than a pixel: the pixel nearest the cell's centre
      const std::int64_t mid = left + floorDiv(2 * h * (2 * i + 1), 2 * kTinySize);
      const std::int64_t nearest = floorDiv(mid + kOne / 2, kOne);
      b.begin[static_cast<std::size_t>(i)] = static_cast<int>(nearest);
      b.end[static_cast<std::size_t>(i)] = static_cast<int>(nearest + 1);
    }
  }
  return b;
}

std::uint8_t cellValue(ConstIdImageView ids, int x0, int x1, int y0, int y1) {
  std::array<int, kColourCount + 1> count{};
  const int cx0 = x0 < 0 ? 0 : x0, cx1 = x1 > ids.width ? ids.width : x1;
  const int cy0 = y0 < 0 ? 0 : y0, cy1 = y1 > ids.height ? ids.height : y1;
  for (int y = cy0; y < cy1; ++y) {
    const std::uint8_t* row = ids.row(y);
    for (int x = cx0; x < cx1; ++x) {
      const std::uint8_t id = row[x];
      assert(id <= kColourCount);
      ++count[id <= kColourCount ? id : kBackground];
    }
  }
  int glove = 0, best = 0;
  std::uint8_t bestId = kBackground;
  for (int id = 1; id <= kColourCount; ++id) {
    const int n = count[static_cast<std::size_t>(id)];
    glove += n;
    if (n > best) {  // strict: ties keep the lowest id
      best = n;
      bestId = static_cast<std::uint8_t>(id);
    }
  }
  const int cellPixels = (x1 - x0) * (y1 - y0);  // outside the image counts as background
  return glove > 0 && 4 * glove >= cellPixels ? bestId : kBackground;
}

}  // namespace

void normaliseToTiny(ConstIdImageView colourIds, const Crop& crop, TinyImage& out) {
  // A crop that is not a finite square within reach of Q16 arithmetic is a caller's fault
  // from outside data (a corrupt record, a diverged tracker): answer "no glove", not UB.
  constexpr float kLimit = 1 << 20;
  const auto finite = [kLimit](float v) { return v > -kLimit && v < kLimit; };
  if (!(crop.halfSize > 0.0f) || !finite(crop.halfSize) || !finite(crop.centreX) ||
      !finite(crop.centreY) || colourIds.empty()) {
    out.ids.fill(kBackground);
    return;
  }
  const CellBounds bx = cellBounds(crop.centreX, crop.halfSize);
  const CellBounds by = cellBounds(crop.centreY, crop.halfSize);
  for (int ty = 0; ty < kTinySize; ++ty) {
    const int y0 = by.begin[static_cast<std::size_t>(ty)], y1 = by.end[static_cast<std::size_t>(ty)];
    for (int tx = 0; tx < kTinySize; ++tx) {
      out.at(tx, ty) = cellValue(colourIds, bx.begin[static_cast<std::size_t>(tx)],
                                 bx.end[static_cast<std::size_t>(tx)], y0, y1);
    }
  }
}

Vec2f imageToTiny(const Crop& crop, Vec2f pixel) {
  const float cell = 2.0f * crop.halfSize / static_cast<float>(kTinySize);
  const Vec2f left(crop.centreX - crop.halfSize, crop.centreY - crop.halfSize);
  return (pixel - left) / cell - Vec2f::Constant(0.5f);
}

Vec2f tinyToImage(const Crop& crop, Vec2f tinyPixel) {
  const float cell = 2.0f * crop.halfSize / static_cast<float>(kTinySize);
  const Vec2f left(crop.centreX - crop.halfSize, crop.centreY - crop.halfSize);
  return left + (tinyPixel + Vec2f::Constant(0.5f)) * cell;
}

}  // namespace chromocap
