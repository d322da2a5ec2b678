// Per-pixel colour classification by a precomputed lookup table (§4.1.2, §5.3.1).
//
// A pixel I is white balanced (W I) and labelled with the colour k minimising the Mahalanobis
// distance ||W I - mu_k||_Sigma_k, or background when even the best distance is >= T (the
// thesis uses T = 3). Evaluating ten quadratic forms per pixel is too slow on the board, so
// the classifier tabulates the answer over RGB quantised to kColourLutBits bits per channel
// (32^3 bins of 8x8x8 levels = 32 KiB, small enough for the L2 cache of a Cortex-A53). A bin is
// evaluated at its representative value 8b + 4 (an actual pixel value), so the table equals
// the exact rule at those values and may differ from it for other pixels of a bin that a
// decision boundary crosses.
//
// Cost of a rebuild (setWhiteBalance / setThreshold / construction): 32768 bins x 10 colours
// = 327,680 3x3 quadratic forms: measured 1.0 ms on one core of the (shared, loaded) AMD EPYC
// development machine, -O2; expect several ms on a Cortex-A53 (not measured on hardware).
// Re-estimating W every frame (§5.3.5) is affordable at 30 fps; if it is not on a given
// board, rebuild every few frames. Classification itself is one table read per pixel.
// No allocation after construction.
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/image.h"
#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <vector>

namespace chromocap {

inline constexpr float kDefaultColourThreshold = 3.0f;  // §5.3.1: T = 3

class ColourClassifier {
 public:
  // Builds the table for W = identity and T = kDefaultColourThreshold. The model must pass
  // validateColourModel (a covariance that cannot be inverted is a bug in the caller).
  explicit ColourClassifier(const ColourModel& model);

  // Each rebuilds the table (cost above).
  void setWhiteBalance(const Mat3f& w);
  void setThreshold(float t);
  const Mat3f& whiteBalance() const { return whiteBalance_; }
  float threshold() const { return threshold_; }

  // Writes colour ids (1..kColourCount or kBackground) for every pixel. `out` must have the
  // image's width and height.
  void classify(const RgbImageView& image, IdImageView out) const;

  std::uint8_t classifyPixel(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    constexpr int kShift = 8 - kColourLutBits;
    return lut_[(static_cast<std::size_t>(r >> kShift) << (2 * kColourLutBits)) |
                (static_cast<std::size_t>(g >> kShift) << kColourLutBits) |
                static_cast<std::size_t>(b >> kShift)];
  }

 private:
  void rebuild();

  std::array<Vec3f, kColourCount> mean_{};
  std::array<Mat3f, kColourCount> precision_{};  // Sigma_k^-1
  Mat3f whiteBalance_ = Mat3f::Identity();
  float threshold_ = kDefaultColourThreshold;
  std::vector<std::uint8_t> lut_;  // allocated once, 2^(3 * kColourLutBits) entries
};

// Optional clean-up of a classified id map: a 3x3 two-thirds majority filter. A pixel takes
// the id held by at least two thirds of its 3x3 neighbourhood (6 of 9; pixels outside the
// image do not vote) and otherwise keeps its own. This removes isolated and paired
// misclassified pixels (sensor noise, texture), one-pixel lines and fills one-pixel holes,
// while a bar two pixels wide survives whole, tips included, and convex corners are not
// rounded off (a corner pixel sees only 5 of 9 against it; a plain majority would erode both).
//
// Why this instead of the bilateral filter of §4.1.2: it runs on 1 byte a pixel rather than 3,
// needs no floating point or weight table, and it removes the same speckle the bilateral
// filter prevents; it does not restore colour edges blurred by the camera, which the
// Mahalanobis threshold already handles by rejecting mixed pixels. `in` and `out` must have
// the same size and must not overlap.
void denoiseIds(ConstIdImageView in, IdImageView out);

}  // namespace chromocap
