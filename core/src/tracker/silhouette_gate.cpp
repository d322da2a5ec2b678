// The pose prior's gate on the classified pixels; contract and choices in the header.
#include "tracker/silhouette_gate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace chromocap::tracking {
namespace {

constexpr std::uint16_t kFar = 60000;  // no silhouette pixel near; + 4 still fits 16 bits
constexpr int kStraight = 3, kDiagonal = 4;  // chamfer 3-4: one pixel is 3 units

inline void relax(std::uint16_t& d, std::uint16_t neighbour, int step) {
  const int via = neighbour + step;
  if (via < d) d = static_cast<std::uint16_t>(via);
}

// row[x] against the finished row `other` (the one above or below): straight over x,
// diagonal over x - 1 and x + 1, inside x0..x1.
void fromRow(std::uint16_t* row, const std::uint16_t* other, int x0, int x1) {
  relax(row[x0], other[x0], kStraight);
  if (x0 + 1 < x1) relax(row[x0], other[x0 + 1], kDiagonal);
  for (int x = x0 + 1; x + 1 < x1; ++x) {
    const int via = std::min(other[x] + kStraight, std::min(other[x - 1], other[x + 1]) + kDiagonal);
    row[x] = static_cast<std::uint16_t>(std::min<int>(row[x], via));
  }
  if (x1 - 1 > x0) {
    relax(row[x1 - 1], other[x1 - 1], kStraight);
    relax(row[x1 - 1], other[x1 - 2], kDiagonal);
  }
}

}  // namespace

SilhouetteGate::SilhouetteGate(int width, int height, const SilhouetteGateParams& params)
    : width_(width),
      height_(height),
      params_(params),
      distance_(width, height, kFar),
      admitted_(static_cast<std::size_t>(width + height) + 1, 0) {}

void SilhouetteGate::forget() {
  armed_ = false;
  haveCentre_ = false;
  shiftX_ = shiftY_ = 0;
}

void SilhouetteGate::predict(ConstIdImageView silhouette, const ImageRegion& rendered, int handSide) {
  const ImageRegion r = rendered.clippedTo(width_, height_);
  std::int64_t sumX = 0, sumY = 0;
  int n = 0;
  ImageRegion bounds{width_, height_, 0, 0};
  for (int y = r.y0; y < r.y1; ++y) {
    const std::uint8_t* row = silhouette.row(y);
    std::int32_t rowX = 0;  // below width^2 / 2: any frame under 46,000 pixels wide
    std::int32_t rowCount = 0;
    for (int x = r.x0; x < r.x1; ++x) {  // no branch: counts and sums
      const int g = row[x] != kBackground ? 1 : 0;
      rowX += g * x;
      rowCount += g;
    }
    if (rowCount == 0) continue;
    n += rowCount;
    sumX += rowX;
    sumY += static_cast<std::int64_t>(rowCount) * y;
    int first = r.x0, last = r.x1 - 1;  // the row's first and last silhouette pixels
    while (row[first] == kBackground) ++first;
    while (row[last] == kBackground) --last;
    bounds = {std::min(bounds.x0, first), std::min(bounds.y0, y), std::max(bounds.x1, last + 1),
              std::max(bounds.y1, y + 1)};
  }
  if (n == 0) {
    forget();
    return;
  }
  const float cx = static_cast<float>(sumX) / static_cast<float>(n);
  const float cy = static_cast<float>(sumY) / static_cast<float>(n);
  const float mx = haveCentre_ ? cx - centreX_ : 0.0f, my = haveCentre_ ? cy - centreY_ : 0.0f;
  centreX_ = cx;
  centreY_ = cy;
  haveCentre_ = true;
  shiftX_ = static_cast<int>(std::lround(mx));
  shiftY_ = static_cast<int>(std::lround(my));
  // Half the last motion on top: a hand that starts, stops or turns is off the constant-velocity
  // guess by about that much.
  reach_ = std::max(params_.minReach, static_cast<int>(std::lround(params_.reachFraction * static_cast<float>(handSide)))) +
           static_cast<int>(std::lround(0.5f * std::hypot(mx, my)));
  reach_ = std::min(reach_, width_ + height_);  // farther than the frame reaches nothing new
  box_ = ImageRegion{bounds.x0 - reach_, bounds.y0 - reach_, bounds.x1 + reach_, bounds.y1 + reach_}
             .clippedTo(width_, height_);
  // Seeds: the silhouette's pixels inside the rendered region (only its columns xa..xb of the
  // rows it covers can hold any), kFar everywhere else in the box.
  const int xa = std::clamp(r.x0, box_.x0, box_.x1), xb = std::clamp(r.x1, box_.x0, box_.x1);
  for (int y = box_.y0; y < box_.y1; ++y) {
    const std::uint8_t* in = silhouette.row(y);
    std::uint16_t* out = &distance_.at(0, y);
    std::fill(out + box_.x0, out + box_.x1, kFar);
    if (y < r.y0 || y >= r.y1) continue;
    for (int x = xa; x < xb; ++x)
      if (in[x] != kBackground) out[x] = 0;
  }
  chamfer();
  area_ = n;
  handSide_ = handSide;
  armed_ = true;
}

// Two raster passes of the 3-4 chamfer mask inside box_ (a pixel outside the box is never
// nearer to the silhouette than the box's own border pixels are, for what the gate asks).
// Each pass takes the three neighbours of the row already done first, a loop without a
// carried dependency, then the one in its own row in scan order: a minimum does not depend on
// the order its terms are taken in, and the row already done is final, so the distances are
// those of the one-pixel-at-a-time passes.
void SilhouetteGate::chamfer() {
  const int x0 = box_.x0, x1 = box_.x1, y0 = box_.y0, y1 = box_.y1;
  for (int y = y0; y < y1; ++y) {
    std::uint16_t* row = &distance_.at(0, y);
    if (y > y0) fromRow(row, &distance_.at(0, y - 1), x0, x1);
    for (int x = x0 + 1; x < x1; ++x) relax(row[x], row[x - 1], kStraight);
  }
  for (int y = y1 - 1; y >= y0; --y) {
    std::uint16_t* row = &distance_.at(0, y);
    if (y + 1 < y1) fromRow(row, &distance_.at(0, y + 1), x0, x1);
    for (int x = x1 - 2; x >= x0; --x) relax(row[x], row[x + 1], kStraight);
  }
}

bool SilhouetteGate::allows(int x, int y) const { return within(x, y, reach_); }

ImageRegion SilhouetteGate::movedBox() const {
  if (!armed_) return {};
  return ImageRegion{box_.x0 + shiftX_, box_.y0 + shiftY_, box_.x1 + shiftX_, box_.y1 + shiftY_}.clippedTo(width_, height_);
}

const std::uint16_t* SilhouetteGate::movedDistanceRow(int y) const {
  const int v = y - shiftY_;
  if (!armed_ || v < box_.y0 || v >= box_.y1) return nullptr;
  return &distance_.at(0, v);
}

bool SilhouetteGate::within(int x, int y, int pixels) const {
  const int u = x - shiftX_, v = y - shiftY_;
  return armed_ && box_.contains(u, v) && distance_.at(u, v) <= kStraight * pixels;
}

// Row by row: in row y the prediction's row is v = y - shiftY_, and only the columns whose
// u = x - shiftX_ fall in the box can be allowed; the rest of the row is cut whole. The first
// pass counts the glove pixels within the reach by their distance in whole pixels, so that the
// reach can be shrunk to what maxGrowth admits without a second look at the distances.
GateResult SilhouetteGate::apply(IdImageView ids, const ImageRegion& region) {
  GateResult result;
  if (!armed_) return result;
  const ImageRegion r = region.clippedTo(width_, height_);
  int limit = kStraight * reach_;
  const int xa = std::clamp(box_.x0 + shiftX_, r.x0, r.x1), xb = std::clamp(box_.x1 + shiftX_, r.x0, r.x1);
  const auto predicted = [&](int y) -> const std::uint16_t* {
    const int v = y - shiftY_;
    return v >= box_.y0 && v < box_.y1 ? &distance_.at(0, v) : nullptr;
  };
  std::fill_n(admitted_.begin(), reach_ + 1, 0);
  for (int y = r.y0; y < r.y1; ++y) {
    const std::uint16_t* d = predicted(y);
    if (!d) continue;
    const std::uint8_t* row = ids.row(y);
    for (int x = xa; x < xb; ++x) {
      const int dx = d[x - shiftX_];
      if (row[x] == kBackground || dx > limit) continue;
      ++result.kept;
      ++admitted_[static_cast<std::size_t>(dx / kStraight)];
    }
  }
  if (static_cast<float>(result.kept) < params_.minExplained * static_cast<float>(area_)) return result;
  // More than the hand can have become since the last frame: an object against it. Keep the
  // nearest pixels up to maxGrowth x the predicted area (the silhouette's own pixels, at
  // distance 0, are never more than the area), so the object is not admitted a band a frame.
  const auto allowed = static_cast<int>(params_.maxGrowth * static_cast<float>(area_));
  if (result.kept > allowed) {
    int sum = 0, px = 0;
    while (px <= reach_ && sum + admitted_[static_cast<std::size_t>(px)] <= allowed)
      sum += admitted_[static_cast<std::size_t>(px++)];
    limit = kStraight * px - 1;  // distances below px whole pixels
    result.limited = true;
    result.kept = sum;
  }
  result.applied = true;
  result.reach = limit / kStraight;
  const auto cut = [&](std::uint8_t& id) {
    result.cut += id != kBackground;
    id = kBackground;
  };
  for (int y = r.y0; y < r.y1; ++y) {
    std::uint8_t* row = ids.row(y);
    const std::uint16_t* d = predicted(y);
    if (!d) {
      for (int x = r.x0; x < r.x1; ++x) cut(row[x]);
      continue;
    }
    for (int x = r.x0; x < xa; ++x) cut(row[x]);
    for (int x = xa; x < xb; ++x)
      if (d[x - shiftX_] > limit) cut(row[x]);
    for (int x = xb; x < r.x1; ++x) cut(row[x]);
  }
  return result;
}

}  // namespace chromocap::tracking

namespace chromocap {

Status validateSilhouetteGateParams(const SilhouetteGateParams& p) {
  if (!(p.reachFraction >= 0.0f && p.reachFraction <= 2.0f))
    return Status::error("tracker.silhouette_gate.reach_fraction: must be 0..2");
  if (p.minReach < 1 || p.minReach > 200)
    return Status::error("tracker.silhouette_gate.min_reach: must be 1..200 pixels");
  if (!(p.minExplained >= 0.0f && p.minExplained <= 1.0f))
    return Status::error("tracker.silhouette_gate.min_explained: must be 0..1");
  if (!(p.maxGrowth >= 1.0f && p.maxGrowth <= 100.0f))
    return Status::error("tracker.silhouette_gate.max_growth: must be 1..100");
  if (!(p.attachFraction >= 0.0f && p.attachFraction <= 1.0f))
    return Status::error("tracker.silhouette_gate.attach_fraction: must be 0..1");
  return Status::ok();
}

}  // namespace chromocap
