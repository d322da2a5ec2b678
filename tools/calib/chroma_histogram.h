// §5.2 automatic colour initialisation, step 1: the 100 x 100 normalised-RGB ("chrominance",
// §5.1: (r, g, b) / (r + g + b)) histogram of the glove region, smoothed with a sigma = 1 bin
// Gaussian, and its local maxima (non-maximum suppression), which include one peak per visible
// glove colour.
#pragma once

#include "chromocap/image.h"
#include "chromocap/types.h"

#include <vector>

namespace chromocap::calib {

inline constexpr int kChromaBins = 100;

// (r, g) / (r + g + b); (1/3, 1/3) for black.
Vec2f chromaOf(const Vec3f& rgb);

struct ChromaPeak {
  Vec2f chroma;  // bin centre, refined to sub-bin by the 3x3 centroid
  float height;  // smoothed histogram value (fraction of the counted pixels)
};

class ChromaHistogram {
 public:
  // Counts the pixels of `region` whose r + g + b >= minSum (dark pixels have unstable
  // chrominance), white balanced by `w` first, normalised to sum 1, then smooths (sigma in bins;
  // 0 leaves it raw).
  ChromaHistogram(const RgbImageView& image, const ImageRegion& region, int minSum, float sigma = 1.0f,
                  const Mat3f& w = Mat3f::Identity());

  // Local maxima over the 8-neighbourhood of at least minHeight, highest first, at most maxPeaks.
  std::vector<ChromaPeak> peaks(float minHeight = 0.0003f, int maxPeaks = 24) const;
  float at(int r, int g) const { return bins_[static_cast<std::size_t>(g) * kChromaBins + r]; }
  int counted() const { return counted_; }

 private:
  std::vector<float> bins_;
  int counted_ = 0;
};

}  // namespace chromocap::calib
