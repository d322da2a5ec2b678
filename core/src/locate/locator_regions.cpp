// Regions the tracker derives from a located window (§5.1 -> §4.1.2); contracts in
// histogram_locator.h.
#include "chromocap/histogram_locator.h"

#include <algorithm>
#include <cmath>

namespace chromocap {
namespace {

// The square of side `side` centred at (cx, cy) (pixel-centre coordinates), as whole pixels
// [x0, x1) x [y0, y1), clipped to the frame.
ImageRegion squareAround(float cx, float cy, float side, int width, int height) {
  const float half = 0.5f * side;
  const ImageRegion r{static_cast<int>(std::floor(cx - half + 0.5f)), static_cast<int>(std::floor(cy - half + 0.5f)),
                      static_cast<int>(std::ceil(cx + half + 0.5f)), static_cast<int>(std::ceil(cy + half + 0.5f))};
  return r.clippedTo(width, height);
}

}  // namespace

ImageRegion classificationRegion(const LocatorResult& located, float margin, int width, int height) {
  if (!located.found) return {};
  return squareAround(located.centreX, located.centreY, margin * located.side, width, height);
}

ImageRegion searchRegionAround(const ImageRegion& previous, float factor, int width, int height) {
  if (previous.empty()) return ImageRegion::whole(width, height);
  const float cx = 0.5f * static_cast<float>(previous.x0 + previous.x1) - 0.5f;
  const float cy = 0.5f * static_cast<float>(previous.y0 + previous.y1) - 0.5f;
  const float side = factor * static_cast<float>(std::max(previous.width(), previous.height()));
  return squareAround(cx, cy, side, width, height);
}

}  // namespace chromocap
