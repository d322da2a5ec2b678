#include "tracker/locate_stage.h"

#include <algorithm>

namespace chromocap::tracking {

Result<LocateStage> LocateStage::create(const HistogramLocatorConfig& config, float margin,
                                        int width, int height) {
  Result<HistogramLocator> l = HistogramLocator::create(config, width, height);
  if (!l) return Status::error("tracker.locator: " + l.message());
  return LocateStage(std::move(l.value()), margin);
}

ImageRegion LocateStage::locate(const RgbImageView& frame, const ImageRegion& search,
                                LocatorResult& out) {
  out = {};
  if (locator_.locate(frame, search, out) != 0 || !out.found) return {};
  const ImageRegion r = classificationRegion(out, margin_, frame.width, frame.height);
  // Stay inside the search region: while tracking, that is what keeps a colourful object
  // beside the hand out of the classification.
  return {std::max(r.x0, search.x0), std::max(r.y0, search.y0), std::min(r.x1, search.x1),
          std::min(r.y1, search.y1)};
}

}  // namespace chromocap::tracking
