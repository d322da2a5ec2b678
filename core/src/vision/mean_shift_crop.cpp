// Mean-shift glove localisation with a variable bandwidth (§4.1.2); contract in the header.
#include "chromocap/mean_shift_crop.h"

#include "vision/fixed_point.h"

#include <algorithm>
#include <cassert>
#include <string>
#include <cstdint>

namespace chromocap {
namespace {

using vision::ceilDiv;
using vision::floorDiv;
using vision::isqrt;
using vision::toFixed;

constexpr int kQ = 8;  // window centres and half-sizes are Q8 pixels
constexpr std::int64_t kOne = std::int64_t{1} << kQ;

struct Window {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive pixel bounds
  friend bool operator==(const Window&, const Window&) = default;
};

struct Moments {
  std::int64_t n = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
};

Moments accumulate(ConstIdImageView ids, const Window& w) {
  Moments m;
  for (int y = w.y0; y <= w.y1; ++y) {
    const std::uint8_t* row = ids.row(y);
    std::int64_t count = 0, sx = 0, sxx = 0;
    for (int x = w.x0; x <= w.x1; ++x) {
      const std::int64_t g = row[x] != kBackground ? 1 : 0;
      count += g;
      sx += g * x;
      sxx += g * x * x;
    }
    m.n += count;
    m.sx += sx;
    m.sxx += sxx;
    m.sy += count * y;
    m.syy += count * y * y;
  }
  return m;
}

// The square window of Q8 centre (cx, cy) and Q8 half-size h, clipped to the image.
Window windowAround(std::int64_t cx, std::int64_t cy, std::int64_t h, int width, int height) {
  Window w;
  w.x0 = static_cast<int>(std::max<std::int64_t>(ceilDiv(cx - h, kOne), 0));
  w.x1 = static_cast<int>(std::min<std::int64_t>(floorDiv(cx + h, kOne), width - 1));
  w.y0 = static_cast<int>(std::max<std::int64_t>(ceilDiv(cy - h, kOne), 0));
  w.y1 = static_cast<int>(std::min<std::int64_t>(floorDiv(cy + h, kOne), height - 1));
  return w;
}

struct Centre {
  std::int64_t x, y, halfSize;  // Q8
};

// Mean and bandwidthScale x (larger standard deviation), all from integer sums.
Centre centreOf(const Moments& m, std::int64_t scaleQ8) {
  // n^2 var, exact and >= 0 (Cauchy-Schwarz). Unsigned: n * sxx < n^2 width^2, which fits
  // 64 bits for images up to 1920x1080.
  const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
  const std::uint64_t vx = u(m.n) * u(m.sxx) - u(m.sx) * u(m.sx);
  const std::uint64_t vy = u(m.n) * u(m.syy) - u(m.sy) * u(m.sy);
  const auto nSigma = static_cast<std::int64_t>(isqrt(std::max(vx, vy)));
  return {(m.sx * kOne + m.n / 2) / m.n, (m.sy * kOne + m.n / 2) / m.n, scaleQ8 * nSigma / m.n};
}

// A glove pixel with at least one glove pixel among its 8 neighbours.
bool isConnected(ConstIdImageView ids, int x, int y) {
  if (ids.at(x, y) == kBackground) return false;
  for (int v = std::max(y - 1, 0); v <= std::min(y + 1, ids.height - 1); ++v) {
    for (int u = std::max(x - 1, 0); u <= std::min(x + 1, ids.width - 1); ++u) {
      if ((u != x || v != y) && ids.at(u, v) != kBackground) return true;
    }
  }
  return false;
}

// Bounding box of the connected glove pixels in `w`; empty (x1 < x0) when there are none.
// Only each row's leftmost and rightmost connected pixels can bound the box: every row is
// scanned from both ends up to its first connected pixel.
Window connectedBounds(ConstIdImageView ids, const Window& w) {
  Window box{ids.width, ids.height, -1, -1};
  for (int y = w.y0; y <= w.y1; ++y) {
    int left = w.x0;
    while (left <= w.x1 && !isConnected(ids, left, y)) ++left;
    if (left > w.x1) continue;  // none in this row
    int right = w.x1;
    while (!isConnected(ids, right, y)) --right;  // stops at `left` at the latest
    box.x0 = std::min(box.x0, left);
    box.x1 = std::max(box.x1, right);
    box.y0 = std::min(box.y0, y);
    box.y1 = std::max(box.y1, y);
  }
  return box;
}

// One growth step: every connected glove pixel within `gap` outside `box`, clipped to `limit`,
// joins the box. Pixels of `scanned` (the previous step's area) are not looked at again: those
// outside the box were not connected then and still are not (the ids do not change), and the
// connected ones are inside the box. So each step reads only the band it added, and returns the
// box the full ring would give. `scanned` becomes this step's area.
Window growOnce(ConstIdImageView ids, const Window& box, int gap, const Window& limit, Window& scanned) {
  const Window area{std::max(box.x0 - gap, limit.x0), std::max(box.y0 - gap, limit.y0),
                    std::min(box.x1 + gap, limit.x1), std::min(box.y1 + gap, limit.y1)};
  Window next = box;
  const auto take = [&](int x, int y) {
    if (!isConnected(ids, x, y)) return;
    next.x0 = std::min(next.x0, x);
    next.x1 = std::max(next.x1, x);
    next.y0 = std::min(next.y0, y);
    next.y1 = std::max(next.y1, y);
  };
  for (int y = area.y0; y <= area.y1; ++y) {
    if (y < scanned.y0 || y > scanned.y1) {
      for (int x = area.x0; x <= area.x1; ++x) take(x, y);
      continue;
    }
    for (int x = area.x0; x <= std::min(area.x1, scanned.x0 - 1); ++x) take(x, y);
    for (int x = std::max(area.x0, scanned.x1 + 1); x <= area.x1; ++x) take(x, y);
  }
  scanned = area;
  return next;
}

// The glove's extent from a seed box inside it: the box grows across gaps of at most `gap`
// pixels (the unclassified seams between patches and fingers) until no connected glove pixel
// borders it, never past `limit`. A glove-coloured object further than `gap` from the hand
// (a mousepad, a cube on the desk, Figure 5-3) is never reached, however close it is to the
// window that mean-shift or the locator found. Bounded: each step grows the box or stops.
Window growAcrossGaps(ConstIdImageView ids, Window box, int gap, const Window& limit) {
  const int maxSteps = ids.width + ids.height;
  Window scanned = box;  // nothing outside the seed box has been looked at
  for (int step = 0; step < maxSteps; ++step) {
    const Window next = growOnce(ids, box, gap, limit, scanned);
    if (next == box) break;
    box = next;
  }
  return box;
}

// The gap the growth bridges, from the scale of the window it starts in: seams are a few
// pixels at any distance, and a tenth of the half-size keeps up with a close hand's wider ones.
int gapFor(std::int64_t halfSizeQ8, const MeanShiftParams& p) {
  const std::int64_t g = halfSizeQ8 * toFixed(p.gapScale, kQ) / (kOne * kOne);
  return static_cast<int>(std::max<std::int64_t>(g, p.minGapPixels));
}

// The crop of a grown box: centred on it, side = the longer side.
void cropOf(const Window& box, Crop& out, ImageRegion* extent) {
  out.centreX = static_cast<float>(box.x0 + box.x1) * 0.5f;
  out.centreY = static_cast<float>(box.y0 + box.y1) * 0.5f;
  out.halfSize = static_cast<float>(std::max(box.x1 - box.x0, box.y1 - box.y0) + 1) * 0.5f;
  if (extent) *extent = {box.x0, box.y0, box.x1 + 1, box.y1 + 1};
}

}  // namespace

Status validateMeanShiftParams(const MeanShiftParams& p) {
  if (!(p.bandwidthScale > 0.0f && p.bandwidthScale <= 100.0f)) {
    return Status::error("mean-shift bandwidthScale must be in (0, 100], got " + std::to_string(p.bandwidthScale));
  }
  if (!(p.gapScale >= 0.0f && p.gapScale <= 1.0f)) {
    return Status::error("mean-shift gapScale must be in [0, 1], got " + std::to_string(p.gapScale));
  }
  if (p.minGapPixels < 1 || p.minGapPixels > 64) {
    return Status::error("mean-shift minGapPixels must be in [1, 64], got " + std::to_string(p.minGapPixels));
  }
  if (!(p.seedReach >= 1.0f && p.seedReach <= 100.0f)) {
    return Status::error("mean-shift seedReach must be in [1, 100], got " + std::to_string(p.seedReach));
  }
  if (!(p.enclosureScale >= 1.0f && p.enclosureScale <= 100.0f)) {
    return Status::error("mean-shift enclosureScale must be in [1, 100], got " + std::to_string(p.enclosureScale));
  }
  if (p.maxIterations < 1) {
    return Status::error("mean-shift maxIterations must be >= 1, got " + std::to_string(p.maxIterations));
  }
  if (p.minPixels < 1) {
    return Status::error("mean-shift minPixels must be >= 1, got " + std::to_string(p.minPixels));
  }
  return Status::ok();
}

bool meanShiftCrop(ConstIdImageView ids, const MeanShiftParams& params, Crop& out, ImageRegion* extent) {
  assert(validateMeanShiftParams(params).isOk());
  if (ids.empty()) return false;
  const std::int64_t scaleQ8 = toFixed(params.bandwidthScale, kQ);
  const std::int64_t minPixels = std::max(params.minPixels, 1);  // also in release builds
  Window window{0, 0, ids.width - 1, ids.height - 1};  // spans the image
  Moments m = accumulate(ids, window);
  if (m.n < minPixels) return false;
  for (int iteration = 1; iteration < params.maxIterations; ++iteration) {
    const Centre c = centreOf(m, scaleQ8);
    const Window next = windowAround(c.x, c.y, c.halfSize, ids.width, ids.height);
    if (next == window) break;  // same pixels, same statistics: converged
    window = next;
    m = accumulate(ids, window);
    if (m.n < minPixels) return false;
  }
  const Centre c = centreOf(m, scaleQ8);
  const std::int64_t reach = c.halfSize * toFixed(params.enclosureScale, kQ) / kOne;
  const Window limit = windowAround(c.x, c.y, reach, ids.width, ids.height);
  Window box = connectedBounds(ids, windowAround(c.x, c.y, c.halfSize, ids.width, ids.height));
  if (box.x1 < box.x0) return false;
  box = growAcrossGaps(ids, box, gapFor(c.halfSize, params), limit);
  cropOf(box, out, extent);
  return true;
}

bool seededCrop(ConstIdImageView ids, const Crop& seed, const MeanShiftParams& params, Crop& out,
                ImageRegion* extent) {
  assert(validateMeanShiftParams(params).isOk());
  if (ids.empty() || !(seed.halfSize > 0.0f)) return false;
  const std::int64_t cx = toFixed(seed.centreX, kQ), cy = toFixed(seed.centreY, kQ);
  const std::int64_t h = toFixed(seed.halfSize, kQ);
  const Window limit = windowAround(cx, cy, h * toFixed(params.seedReach, kQ) / kOne, ids.width, ids.height);
  // The seed: the glove pixels around the window's centre (half of it, so that clutter at the
  // window's edge is not taken in); the whole window when its centre falls between fingers.
  Window box = connectedBounds(ids, windowAround(cx, cy, h / 2, ids.width, ids.height));
  if (box.x1 < box.x0) box = connectedBounds(ids, windowAround(cx, cy, h, ids.width, ids.height));
  if (box.x1 < box.x0) return false;
  box = growAcrossGaps(ids, box, gapFor(h, params), limit);
  if (accumulate(ids, box).n < std::max(params.minPixels, 1)) return false;
  cropOf(box, out, extent);
  return true;
}

}  // namespace chromocap
