// §5.2 automatic colour initialisation, step 2: which image peaks are which glove colours. For
// every 3-subset of image peaks and every ordered triple of model peaks (the nominal colours in
// normalised RGB), the 2x3 affine map A with A q_i = p_i is solved exactly and scored on all
// peaks, d(A) = sum_k min_i min(||A q_i - p_k||^2, r^2): each model peak is charged its nearest
// mapped image peak, truncated at the inlier radius r so background peaks and unseen colours cost
// a bounded amount. The best A wins; each model colour then takes its nearest mapped image peak
// within r (one image peak per colour).
#pragma once

#include "chromocap/status.h"
#include "chromocap/types.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace chromocap::calib {

using Affine2x3 = Eigen::Matrix<float, 2, 3>;

struct AlignmentOptions {
  float inlierRadius = 0.03f;  // chrominance units (a bin is 0.01)
  // A's linear part must keep orientation and areas within [1/maxAreaChange, maxAreaChange]: a white-balance
  // change moves and shears the chrominance plane, it does not collapse or explode it.
  float maxAreaChange = 4.0f;
};

struct PeakAlignment {
  Affine2x3 affine = Affine2x3::Zero();
  float cost = 0.0f;
  std::vector<int> peakOfColour;  // per model peak: the image peak index, or -1
  int matched = 0;
};

Vec2f applyAffine(const Affine2x3& a, const Vec2f& q);

// Needs at least three image peaks and three model peaks.
Result<PeakAlignment> alignPeaks(std::span<const Vec2f> imagePeaks, std::span<const Vec2f> modelPeaks,
                                 const AlignmentOptions& options = {});

}  // namespace chromocap::calib
