// §5.3.1 step 1 over the search region: white balance + Gaussian classification, the 3x3
// majority denoise, and the glove pixel count. The id map is frame-sized and kept background
// outside the current region (the previous region is cleared first), so the crop and the tiny
// image, which may reach outside the region, read background there.
#pragma once

#include "chromocap/colour_classifier.h"
#include "chromocap/image.h"

#include <cstdint>

namespace chromocap::tracking {

class RegionClassifier {
 public:
  RegionClassifier(const ColourModel& colours, int width, int height, float threshold, bool denoise);

  // Classifies `region` of `image` (frame-sized); returns the number of glove pixels in it.
  int classify(const RgbImageView& image, const ImageRegion& region);

  ConstIdImageView ids() const { return ids_.view(); }
  ColourClassifier& classifier() { return classifier_; }
  void clear();

 private:
  ColourClassifier classifier_;
  bool denoise_;
  Image<std::uint8_t> raw_;  // before denoising
  Image<std::uint8_t> ids_;
  ImageRegion written_;      // the part of ids_ that may hold glove ids
};

}  // namespace chromocap::tracking
