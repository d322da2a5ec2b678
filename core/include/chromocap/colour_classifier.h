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
// The table depends only on the colour model and T. W is applied to each pixel first, in Q12
// fixed point (WhiteBalanceQ12), so W can change every frame (§5.3.5) or be tried from a cache
// (§5.3.1 recovery) at no cost. The table is looked up at the bin of the white-balanced pixel:
// for W = identity this is exactly the former W-baked table; for another W it is the exact
// rule at the representative of the bin W I falls in, where the former table evaluated W times
// the representative of I's bin (the new one is the closer to the exact rule on the pixel
// itself; colour_classifier_test measures both).
//
// Cost of a table build (construction, setThreshold): 32768 bins x 10 colours = 327,680 3x3
// quadratic forms, 1.0 ms on one core of the development machine. Per pixel: nine integer
// multiply-adds and one table read; classifyRegion fuses the 3x3 denoise and the glove pixel
// count into the same pass (bench/colour_bench.cpp, docs/COLOUR.md).
// No allocation after construction.
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/image.h"
#include "chromocap/types.h"
#include "chromocap/white_balance.h"

#include <array>
#include <cstdint>
#include <vector>

namespace chromocap {

inline constexpr float kDefaultColourThreshold = 3.0f;  // §5.3.1: T = 3
inline constexpr int kDefaultMaxRegionWidth = 2048;

// The table index of a (white-balanced) pixel.
inline std::size_t colourLutIndex(const std::uint8_t* rgb) {
  constexpr int kShift = 8 - kColourLutBits;
  return (static_cast<std::size_t>(rgb[0] >> kShift) << (2 * kColourLutBits)) |
         (static_cast<std::size_t>(rgb[1] >> kShift) << kColourLutBits) |
         static_cast<std::size_t>(rgb[2] >> kShift);
}

// The same for channels already in registers.
inline std::size_t colourLutIndex(int r, int g, int b) {
  constexpr int kShift = 8 - kColourLutBits;
  return (static_cast<std::size_t>(r >> kShift) << (2 * kColourLutBits)) |
         (static_cast<std::size_t>(g >> kShift) << kColourLutBits) | static_cast<std::size_t>(b >> kShift);
}

struct RegionClassifyOptions {
  bool denoise = true;  // the 3x3 two-thirds majority of denoiseIds, fused into the pass
  // §5.3.1 (end): a background-subtraction mask the size of the frame; a pixel whose flag is 0
  // is background whatever its colour. Empty: every pixel may be glove.
  ConstIdImageView foreground{};
};

struct RegionClassification {
  int classified = 0;   // pixels with a colour before the denoise
  int glovePixels = 0;  // pixels with a colour in the output (after the denoise when on)
};

class ColourClassifier {
 public:
  // Builds the table for T = kDefaultColourThreshold; W starts as identity. The model must
  // pass validateColourModel (a covariance that cannot be inverted is a bug in the caller).
  // classifyRegion accepts regions up to maxRegionWidth pixels wide (its row ring buffer).
  explicit ColourClassifier(const ColourModel& model, int maxRegionWidth = kDefaultMaxRegionWidth);

  // The W that classify() and classifyPixel() apply (free: converts W to Q12).
  void setWhiteBalance(const Mat3f& w);
  // Rebuilds the table (cost above).
  void setThreshold(float t);
  const Mat3f& whiteBalance() const { return whiteBalance_; }
  const WhiteBalanceQ12& whiteBalanceQ12() const { return whiteBalanceQ12_; }
  float threshold() const { return threshold_; }
  int maxRegionWidth() const { return maxRegionWidth_; }

  // Writes colour ids (1..kColourCount or kBackground) for every pixel under the current W,
  // without denoise. `out` must have the image's width and height.
  void classify(const RgbImageView& image, IdImageView out) const;

  // §5.3.1 on a region of interest, in one pass: white balance `w` per pixel, table lookup,
  // the foreground mask, the 3x3 two-thirds majority (exactly denoiseIds applied to the
  // region's id map: pixels outside the region do not vote) and the glove pixel count. `out`
  // has the region's size (pixel (0, 0) is (region.x0, region.y0)); an empty `out` only counts
  // (the §5.3.1 recovery search). `region` must lie inside `frame` and be at most
  // maxRegionWidth() wide; a non-empty mask has the frame's size. No allocation. Non-const:
  // it uses the classifier's row ring, so one classifier serves one thread at a time.
  RegionClassification classifyRegion(const RgbImageView& frame, const ImageRegion& region,
                                       const WhiteBalanceQ12& w, const RegionClassifyOptions& options,
                                       IdImageView out);

  // The table entry for an already white-balanced pixel.
  std::uint8_t lookup(const std::uint8_t* balancedRgb) const { return lut_[colourLutIndex(balancedRgb)]; }
  // One pixel under the current W.
  std::uint8_t classifyPixel(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    const std::uint8_t in[3] = {r, g, b};
    std::uint8_t balanced[3];
    whiteBalanceQ12_.apply(in, balanced);
    return lookup(balanced);
  }

 private:
  void rebuild();
  template <bool kMasked>
  int classifyRow(const RgbImageView& frame, const ImageRegion& region, int y,
                  const WhiteBalanceQ12& w, const ConstIdImageView& mask, std::uint8_t* dst) const;

  std::array<Vec3f, kColourCount> mean_{};
  std::array<Mat3f, kColourCount> precision_{};  // Sigma_k^-1
  Mat3f whiteBalance_ = Mat3f::Identity();
  WhiteBalanceQ12 whiteBalanceQ12_{};
  float threshold_ = kDefaultColourThreshold;
  int maxRegionWidth_;
  std::vector<std::uint8_t> lut_;   // allocated once, 2^(3 * kColourLutBits) entries
  std::vector<std::uint8_t> ring_;  // 3 rows of raw ids + 1 output row for count-only calls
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
