// A small tool-side version of §5.1's histogram-based localisation, for `colours fit --box auto`
// (core's HistogramLocator is being written on another branch; this one only serves set-up).
// The glove is the region whose chrominance histogram is most uniform: u(h) = sum_i min(h_i, 0.1)
// over a 10 x 10-bin normalised-RGB histogram of an s x s window (about 1/10 for one colour,
// about 1 for many). Windows are sampled every 6 pixels at six scales with an integral histogram;
// the answer is the weighted mean of (x, y, s), w = exp(-((u - u_max) / (0.05 u_max))^2), which
// the thesis found more reliable than the single best window.
#pragma once

#include "chromocap/image.h"
#include "chromocap/status.h"

namespace chromocap::calib {

struct LocatedGlove {
  ImageRegion window;  // s' x s' around (x', y'), clipped to the image: the glove's core
  ImageRegion box;     // the window grown kBoxGrowth times about its centre: the whole hand, for
                       // the §5.2 fit (the most uniform window leaves out fingertips)
  float uniformity;    // u_max
};
inline constexpr double kBoxGrowth = 2.2;

// minSum: darker pixels (r + g + b below it) are not counted; windows with fewer than a third
// of their pixels counted are skipped.
Result<LocatedGlove> locateGloveByUniformity(const RgbImageView& image, int minSum = 90);

}  // namespace chromocap::calib
