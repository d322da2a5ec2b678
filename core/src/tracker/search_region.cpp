#include "tracker/search_region.h"

#include <algorithm>
#include <cmath>

namespace chromocap::tracking {

ImageRegion SearchRegion::next() {
  const bool periodic = params_.fullSearchInterval > 0 && sinceFull_ >= params_.fullSearchInterval;
  full_ = !tracking_ || periodic;
  if (full_) {
    sinceFull_ = 0;
    return ImageRegion::whole(width_, height_);
  }
  ++sinceFull_;
  return aroundLast();
}

ImageRegion SearchRegion::aroundLast() const {
  const float half = std::max((1.0f + params_.margin) * last_.halfSize,
                              static_cast<float>(params_.minHalfSize));
  const ImageRegion r{static_cast<int>(std::floor(last_.centreX - half)),
                      static_cast<int>(std::floor(last_.centreY - half)),
                      static_cast<int>(std::ceil(last_.centreX + half)) + 1,
                      static_cast<int>(std::ceil(last_.centreY + half)) + 1};
  return r.clippedTo(width_, height_);
}

ImageRegion handRegion(const ImageRegion& hand, const ImageRegion& classified) {
  const int m = static_cast<int>(std::ceil(kHandMargin * static_cast<float>(std::max(hand.width(), hand.height()))));
  return {std::max(hand.x0 - m, classified.x0), std::max(hand.y0 - m, classified.y0),
          std::min(hand.x1 + m, classified.x1), std::min(hand.y1 + m, classified.y1)};
}

void SearchRegion::found(const Crop& crop) {
  tracking_ = true;
  last_ = crop;
}

void SearchRegion::lost() {
  tracking_ = false;
  sinceFull_ = 0;
}

}  // namespace chromocap::tracking
