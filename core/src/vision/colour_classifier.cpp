// The lookup-table colour classifier (§5.3.1); see colour_classifier.h for the contract.
#include "chromocap/colour_classifier.h"

#include <Eigen/LU>

#include <cassert>
#include <cstddef>

namespace chromocap {
namespace {

constexpr int kBins = 1 << kColourLutBits;

// A precision matrix as the six coefficients of its quadratic form, off-diagonals doubled.
struct QuadraticForm {
  float xx, yy, zz, xy2, xz2, yz2;
  float operator()(float dx, float dy, float dz) const {
    return xx * dx * dx + yy * dy * dy + zz * dz * dz + xy2 * dx * dy + xz2 * dx * dz +
           yz2 * dy * dz;
  }
};

// The value a bin is evaluated at: an actual pixel value near the bin's middle.
constexpr float binValue(int bin) {
  return static_cast<float>(bin * kColourLutBinWidth + kColourLutBinWidth / 2);
}

}  // namespace

ColourClassifier::ColourClassifier(const ColourModel& model)
    : lut_(static_cast<std::size_t>(kBins) * kBins * kBins, kBackground) {
  assert(validateColourModel(model).isOk());
  for (int k = 0; k < kColourCount; ++k) {
    const ColourGaussian& g = model.colours[static_cast<std::size_t>(k)];
    mean_[static_cast<std::size_t>(k)] = g.mean;
    precision_[static_cast<std::size_t>(k)] = g.covariance.inverse();
  }
  rebuild();
}

void ColourClassifier::setWhiteBalance(const Mat3f& w) {
  whiteBalance_ = w;
  rebuild();
}

void ColourClassifier::setThreshold(float t) {
  threshold_ = t;
  rebuild();
}

void ColourClassifier::rebuild() {
  std::array<QuadraticForm, kColourCount> forms{};
  for (std::size_t k = 0; k < forms.size(); ++k) {
    const Mat3f& p = precision_[k];
    forms[k] = {p(0, 0), p(1, 1), p(2, 2), p(0, 1) + p(1, 0), p(0, 2) + p(2, 0),
                p(1, 2) + p(2, 1)};
  }
  const float limit = threshold_ * threshold_;  // compare squared distances
  // W I = W.col(0) r + W.col(1) g + W.col(2) b: tabulate each column's contribution once.
  std::array<Vec3f, kBins> byR{}, byG{}, byB{};
  for (int i = 0; i < kBins; ++i) {
    byR[static_cast<std::size_t>(i)] = whiteBalance_.col(0) * binValue(i);
    byG[static_cast<std::size_t>(i)] = whiteBalance_.col(1) * binValue(i);
    byB[static_cast<std::size_t>(i)] = whiteBalance_.col(2) * binValue(i);
  }
  std::uint8_t* out = lut_.data();
  for (const Vec3f& r : byR) {
    for (const Vec3f& g : byG) {
      const Vec3f rg = r + g;
      for (const Vec3f& b : byB) {
        const Vec3f v = rg + b;
        float best = limit;
        std::uint8_t id = kBackground;
        for (std::size_t k = 0; k < forms.size(); ++k) {
          const Vec3f& mu = mean_[k];
          const float q = forms[k](v.x() - mu.x(), v.y() - mu.y(), v.z() - mu.z());
          if (q < best) {  // strict: ties keep the lower id
            best = q;
            id = static_cast<std::uint8_t>(k + 1);
          }
        }
        *out++ = id;
      }
    }
  }
}

void ColourClassifier::classify(const RgbImageView& image, IdImageView out) const {
  assert(out.width == image.width && out.height == image.height);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* in = image.row(y);
    std::uint8_t* ids = out.row(y);
    for (int x = 0; x < image.width; ++x, in += 3) ids[x] = classifyPixel(in[0], in[1], in[2]);
  }
}

}  // namespace chromocap
