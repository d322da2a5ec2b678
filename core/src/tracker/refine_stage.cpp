#include "tracker/refine_stage.h"

#include <algorithm>

namespace chromocap::tracking {

Result<RefineStage> RefineStage::create(const ColourModel& colours, const Garment& garment,
                                        int width, int height, const PoseAssistedConfig& config) {
  Result<PoseAssistedClassifier> c = PoseAssistedClassifier::create(colours, garment, config);
  if (!c) return c.status();
  return RefineStage(std::move(c.value()), width, height);
}

RefineStage::RefineStage(PoseAssistedClassifier classifier, int width, int height)
    : classifier_(std::move(classifier)), colours_(width, height), patches_(width, height) {}

void RefineStage::clear() {
  for (int y = written_.y0; y < written_.y1; ++y) {
    std::fill_n(&colours_.at(written_.x0, y), written_.width(), kBackground);
    std::fill_n(&patches_.at(written_.x0, y), written_.width(), kBackground);
  }
  written_ = {};
}

int RefineStage::refine(const RgbImageView& frame, const ImageRegion& region,
                        const WhiteBalanceQ12& w, ConstIdImageView predicted, float cropSide) {
  clear();
  written_ = region;
  PoseAssistedInput in;
  in.frame = frame;
  in.region = region;
  in.whiteBalance = w;
  in.predicted = predicted;
  in.cropScale = std::max(cropSide, 1.0f);
  in.foreground = foreground_;
  const PoseAssistedOutput out{subView(colours_.view(), region), subView(patches_.view(), region)};
  return classifier_.classify(in, out).classified;
}

}  // namespace chromocap::tracking
