#include "uniformity_locator.h"

#include "chromocap/histogram_locator.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace chromocap::calib {

Result<LocatedGlove> locateGloveByUniformity(const RgbImageView& image, int minSum) {
  HistogramLocatorConfig config;
  config.minIntensitySum = minSum;
  Result<HistogramLocator> locator = HistogramLocator::create(config, image.width, image.height);
  if (!locator) return Result<LocatedGlove>::error("locate: " + locator.message());
  LocatorResult r;
  locator->locate(image, ImageRegion::whole(image.width, image.height), r);
  if (!r.found)
    return Result<LocatedGlove>::error("locate: nothing in the photograph is colourful enough to be the glove "
                                       "(uniformity " + std::to_string(r.uMax) + "); draw the box with --box X,Y,W,H");
  auto square = [&](double side) {
    const double h = 0.5 * side;
    return ImageRegion{static_cast<int>(std::floor(r.centreX - h)), static_cast<int>(std::floor(r.centreY - h)),
                       static_cast<int>(std::ceil(r.centreX + h)), static_cast<int>(std::ceil(r.centreY + h))}
        .clippedTo(image.width, image.height);
  };
  return LocatedGlove{square(r.side), square(kBoxGrowth * r.side), r.uMax};
}

}  // namespace chromocap::calib
