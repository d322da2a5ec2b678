// Fitting and validation of the Gaussian colour model (§5.2).
#include "chromocap/colour_model.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <string>

namespace chromocap {

Status validateColourGaussian(const ColourGaussian& g) {
  if (!g.mean.allFinite() || !g.covariance.allFinite()) {
    return Status::error("mean or covariance is not finite");
  }
  if (!g.covariance.isApprox(g.covariance.transpose(), 1e-5f)) {
    return Status::error("covariance is not symmetric");
  }
  const Eigen::LLT<Mat3f> llt(g.covariance);
  if (llt.info() != Eigen::Success || g.covariance.determinant() <= 0.0f) {
    return Status::error("covariance is not positive definite");
  }
  return Status::ok();
}

Status validateColourModel(const ColourModel& model) {
  for (int c = 0; c < kColourCount; ++c) {
    if (Status s = validateColourGaussian(model.colours[static_cast<std::size_t>(c)]); !s) {
      return Status::error("colour " + std::to_string(c + 1) + ": " + s.message());
    }
  }
  return Status::ok();
}

Result<ColourModel> fitColourModel(std::span<const std::vector<RgbSample>> samples) {
  if (samples.size() != static_cast<std::size_t>(kColourCount)) {
    return Result<ColourModel>::error("fitColourModel: expected samples for " +
                                      std::to_string(kColourCount) + " colours, got " +
                                      std::to_string(samples.size()));
  }
  ColourModel model;
  for (int c = 0; c < kColourCount; ++c) {
    const std::vector<RgbSample>& pixels = samples[static_cast<std::size_t>(c)];
    if (pixels.size() < static_cast<std::size_t>(kMinColourSamples)) {
      return Result<ColourModel>::error(
          "fitColourModel: colour " + std::to_string(c + 1) + " has " +
          std::to_string(pixels.size()) + " samples, needs at least " +
          std::to_string(kMinColourSamples));
    }
    // Accumulate in double: a million samples of 255^2 exceed float's exact range.
    Vec3d sum = Vec3d::Zero();
    Mat3d outer = Mat3d::Zero();
    for (const RgbSample& p : pixels) {
      const Vec3d v(p[0], p[1], p[2]);
      sum += v;
      outer += v * v.transpose();
    }
    const double n = static_cast<double>(pixels.size());
    const Vec3d mean = sum / n;
    Mat3d cov = (outer - n * mean * mean.transpose()) / (n - 1.0);
    cov.diagonal().array() += static_cast<double>(kColourQuantisationVariance);
    ColourGaussian& g = model.colours[static_cast<std::size_t>(c)];
    g.mean = mean.cast<float>();
    g.covariance = (0.5 * (cov + cov.transpose())).cast<float>();
  }
  if (Status s = validateColourModel(model); !s) {
    return Result<ColourModel>::error("fitColourModel: " + s.message());
  }
  return model;
}

}  // namespace chromocap
