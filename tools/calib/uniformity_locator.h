// `colours fit --box auto`: where the glove is in a set-up photograph, by §5.1's histogram
// localisation (core's HistogramLocator: the most uniform chrominance histogram, the weighted
// mean of (x, y, s) around the weight's mode, so a glove-coloured object elsewhere does not pull
// the answer toward it), and the box the §5.2 fit reads around it.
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

// minSum: darker pixels (r + g + b below it) count as not colourful. An image with nothing
// colourful enough to be a glove (§5.1's u_max below HistogramLocatorConfig::minUniformity)
// is an error that says so.
Result<LocatedGlove> locateGloveByUniformity(const RgbImageView& image, int minSum = 90);

}  // namespace chromocap::calib
