#include "tracker/region_classifier.h"

#include <algorithm>

namespace chromocap::tracking {

RegionClassifier::RegionClassifier(const ColourModel& colours, int width, int height,
                                   float threshold, bool denoise)
    : classifier_(colours), denoise_(denoise), raw_(width, height), ids_(width, height) {
  classifier_.setThreshold(threshold);
}

void RegionClassifier::clear() {
  for (int y = written_.y0; y < written_.y1; ++y)
    std::fill_n(&ids_.at(written_.x0, y), written_.width(), kBackground);
  written_ = {};
}

int RegionClassifier::classify(const RgbImageView& image, const ImageRegion& region) {
  clear();
  const RgbImageView in = subView(image, region);
  const IdImageView out = subView(ids_.view(), region);
  if (denoise_) {
    const IdImageView raw = subView(raw_.view(), region);
    classifier_.classify(in, raw);
    denoiseIds(raw, out);
  } else {
    classifier_.classify(in, out);
  }
  written_ = region;
  int glove = 0;
  for (int y = 0; y < out.height; ++y) {
    const std::uint8_t* row = out.row(y);
    for (int x = 0; x < out.width; ++x) glove += row[x] != kBackground;
  }
  return glove;
}

}  // namespace chromocap::tracking
