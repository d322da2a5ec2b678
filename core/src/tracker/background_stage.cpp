#include "tracker/background_stage.h"

#include <algorithm>
#include <cmath>

namespace chromocap::tracking {

Result<BackgroundStage> BackgroundStage::create(const StaticCameraConfig& config, int width, int height) {
  Result<BackgroundModel> m = BackgroundModel::create(config.model, width, height);
  if (!m) return Status::error("tracker.static_camera.model: " + m.message());
  return BackgroundStage(std::move(m.value()), config, width, height);
}

void BackgroundStage::mask(const RgbImageView& frame, const ImageRegion& region) {
  model_.foreground(frame, region, mask_.view());  // cannot fail: sizes fixed at create()
}

void BackgroundStage::learn(const RgbImageView& frame, const ImageRegion& hand) {
  if (!hand.empty()) {
    // Grown: the box holds the classified glove pixels; the margin covers fingertips and
    // edges that did not classify, the blur and the shadow the hand casts.
    const int m = static_cast<int>(
        std::ceil(config_.freezeGrowth * static_cast<float>(std::max(hand.width(), hand.height()))));
    held_ = ImageRegion{hand.x0 - m, hand.y0 - m, hand.x1 + m, hand.y1 + m}.clippedTo(mask_.width(), mask_.height());
    holdLeft_ = config_.holdFrames;
    frozen_ = held_;
  } else if (holdLeft_ > 0) {
    --holdLeft_;
    frozen_ = held_;
  } else {
    frozen_ = {};
  }
  model_.update(frame, frozen_, firstRow_, config_.updateRowStride);  // sizes fixed at create()
  firstRow_ = (firstRow_ + 1) % config_.updateRowStride;
}

void BackgroundStage::forget() {
  model_.forget();
  frozen_ = held_ = {};
  holdLeft_ = 0;
  firstRow_ = 0;
}

}  // namespace chromocap::tracking
