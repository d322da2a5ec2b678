#include "tracker/locate_stage.h"

#include "tracker/background_stage.h"

#include <algorithm>

namespace chromocap::tracking {

Result<LocateStage> LocateStage::create(const HistogramLocatorConfig& config, float margin,
                                        int width, int height) {
  Result<HistogramLocator> l = HistogramLocator::create(config, width, height);
  if (!l) return Status::error("tracker.locator: " + l.message());
  return LocateStage(std::move(l.value()), margin);
}

ImageRegion LocateStage::regionAround(const LocatorResult& located, const ImageRegion& search) const {
  const ImageRegion r = classificationRegion(located, margin_, locator_.width(), locator_.height());
  // Stay inside the search region: while tracking, that is what keeps a colourful object
  // beside the hand out of the classification.
  return {std::max(r.x0, search.x0), std::max(r.y0, search.y0), std::min(r.x1, search.x1),
          std::min(r.y1, search.y1)};
}

ConstIdImageView LocateStage::foreground(const RgbImageView& frame, const ImageRegion& search) {
  if (!background_) return {};
  background_->mask(frame, search);
  return background_->foreground();
}

ImageRegion LocateStage::locate(const RgbImageView& frame, const ImageRegion& search,
                                LocatorResult& out) {
  out = {};
  if (locator_.locate(frame, search, out, foreground(frame, search)) != 0 || !out.found) return {};
  return regionAround(out, search);
}

int LocateStage::locateModes(const RgbImageView& frame, const ImageRegion& search,
                             std::span<LocatorResult> modes, std::span<ImageRegion> regions) {
  modes[0] = {};
  const int found = locator_.locateModes(frame, search, modes, foreground(frame, search));
  for (int m = 0; m < found; ++m)
    regions[static_cast<std::size_t>(m)] = regionAround(modes[static_cast<std::size_t>(m)], search);
  return std::max(found, 0);
}

}  // namespace chromocap::tracking
