// §5.1: the histogram search for the most colourful region inside the search region, and the
// region to classify around it. Without the stage the search region is classified as it is.
#pragma once

#include "chromocap/histogram_locator.h"
#include "chromocap/status.h"

#include <optional>
#include <span>

namespace chromocap::tracking {

class BackgroundStage;

class LocateStage {
 public:
  static Result<LocateStage> create(const HistogramLocatorConfig& config, float margin,
                                    int width, int height);

  // The region to classify inside `search`, or an empty region when no colourful window was
  // found there. `out` receives the locator's answer.
  ImageRegion locate(const RgbImageView& frame, const ImageRegion& search, LocatorResult& out);
  // The first modes.size() modes (HistogramLocator::locateModes) and the region to classify
  // around each; returns how many were found (0 leaves modes[0] with the not-found answer).
  int locateModes(const RgbImageView& frame, const ImageRegion& search,
                  std::span<LocatorResult> modes, std::span<ImageRegion> regions);
  // A static camera's background (background_stage.h): every later search masks `search` with
  // the foreground first, so the learnt scene counts as non-colourful (§5.1, last paragraph).
  // The stage must outlive this one; nullptr: no mask.
  void useBackground(BackgroundStage* background) { background_ = background; }

 private:
  LocateStage(HistogramLocator locator, float margin) : locator_(std::move(locator)), margin_(margin) {}
  ImageRegion regionAround(const LocatorResult& located, const ImageRegion& search) const;

  ConstIdImageView foreground(const RgbImageView& frame, const ImageRegion& search);

  HistogramLocator locator_;
  float margin_;
  BackgroundStage* background_ = nullptr;
};

}  // namespace chromocap::tracking
