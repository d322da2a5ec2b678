#include "tracker/classify_stage.h"

#include "tracker/background_stage.h"

#include <algorithm>

namespace chromocap::tracking {

Result<ClassifyStage> ClassifyStage::create(const ColourModel& colours, const Garment& garment,
                                            int width, int height,
                                            const ClassifyStageConfig& config) {
  Result<WhiteBalanceTracker> wb =
      WhiteBalanceTracker::create(colours, garment, Mat3f::Identity(), config.whiteBalance);
  if (!wb) return wb.status();
  ColourClassifier classifier(colours, width);
  classifier.setThreshold(config.threshold);
  return ClassifyStage(std::move(classifier), std::move(wb.value()), colours, garment, width,
                       height, config);
}

ClassifyStage::ClassifyStage(ColourClassifier classifier, WhiteBalanceTracker whiteBalance,
                             const ColourModel& colours, const Garment& garment, int width,
                             int height, const ClassifyStageConfig& config)
    : classifier_(std::move(classifier)),
      whiteBalance_(std::move(whiteBalance)),
      colours_(colours),
      garment_(garment),
      config_(config),
      ids_(width, height) {}

void ClassifyStage::clear() {
  for (int y = written_.y0; y < written_.y1; ++y)
    std::fill_n(&ids_.at(written_.x0, y), written_.width(), kBackground);
  written_ = {};
}

void ClassifyStage::keepOnly(const ImageRegion& keep) {
  for (int y = written_.y0; y < written_.y1; ++y) {
    std::uint8_t* row = &ids_.at(0, y);
    if (y < keep.y0 || y >= keep.y1) {
      std::fill(row + written_.x0, row + written_.x1, kBackground);
      continue;
    }
    std::fill(row + written_.x0, row + std::clamp(keep.x0, written_.x0, written_.x1), kBackground);
    std::fill(row + std::clamp(keep.x1, written_.x0, written_.x1), row + written_.x1, kBackground);
  }
}

void ClassifyStage::restart() {
  clear();
  whiteBalance_.restart(setUp_);  // allocation-free: Tracker::reset() may run per frame
}

void ClassifyStage::setWhiteBalance(const Mat3f& w) {
  setUp_ = w;
  // Set-up path: a new tracker of illuminations whose first reference is w (validated once by
  // create(), so this cannot fail).
  whiteBalance_ = std::move(
      WhiteBalanceTracker::create(colours_, garment_, w, config_.whiteBalance).value());
}

int ClassifyStage::classify(const RgbImageView& image, const ImageRegion& region,
                            int expectedPixels, int minPixels, bool& recoverySearched) {
  clear();
  const IdImageView out = subView(ids_.view(), region);
  written_ = region;
  RegionClassifyOptions options;
  options.denoise = config_.denoise;
  if (background_) {
    background_->mask(image, region);
    options.foreground = background_->foreground();
  }
  recoverySearched = false;
  if (!config_.adaptWhiteBalance) {
    return classifier_.classifyRegion(image, region, whiteBalance_.whiteBalanceQ12(), options, out)
        .glovePixels;
  }
  const WhiteBalanceClassification c =
      whiteBalance_.classify(classifier_, image, region, options, expectedPixels, out, minPixels);
  recoverySearched = c.searched;
  return c.classification.glovePixels;
}

void ClassifyStage::updateWhiteBalance(const RgbImageView& image, const ImageRegion& region,
                                       ConstIdImageView posePatches,
                                       ConstIdImageView refinedColours) {
  if (config_.adaptWhiteBalance) whiteBalance_.update(image, region, posePatches, refinedColours);
}

}  // namespace chromocap::tracking
