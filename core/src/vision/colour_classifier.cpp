// The lookup-table colour classifier (§5.3.1); see colour_classifier.h for the contract.
#include "chromocap/colour_classifier.h"

#include "simd/colour_kernels.h"
#include "vision/majority_row.h"

#include <Eigen/LU>

#include <algorithm>
#include <cassert>
#include <cstddef>

namespace chromocap {
namespace {

constexpr int kBins = 1 << kColourLutBits;
static_assert(simd::kColourKernelBits == kColourLutBits && simd::kColourKernelFractionBits == kWhiteBalanceFractionBits,
              "the SIMD colour index must be colourLutIndex of WhiteBalanceQ12");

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

ColourClassifier::ColourClassifier(const ColourModel& model, int maxRegionWidth)
    : maxRegionWidth_(std::max(maxRegionWidth, 1)),
      lut_(static_cast<std::size_t>(kBins) * kBins * kBins, kBackground),
      ring_(4 * static_cast<std::size_t>(maxRegionWidth_), kBackground) {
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
  whiteBalanceQ12_ = WhiteBalanceQ12::fromMatrix(w);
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
  // The table is indexed by the white-balanced pixel: evaluate each bin at its representative.
  std::array<float, kBins> value{};
  for (int i = 0; i < kBins; ++i) value[static_cast<std::size_t>(i)] = binValue(i);
  std::uint8_t* out = lut_.data();
  for (const float r : value) {
    for (const float g : value) {
      for (const float b : value) {
        const Vec3f v(r, g, b);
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
    const std::uint8_t* const lut = lut_.data();
    const WhiteBalanceKernel balance(whiteBalanceQ12_);
    for (int x = 0; x < image.width; ++x, in += 3) {
      int r, g, b;
      balance(in, r, g, b);
      ids[x] = lut[colourLutIndex(r, g, b)];
    }
  }
}

template <bool kMasked>
int ColourClassifier::classifyRow(const RgbImageView& frame, const ImageRegion& region, int y,
                                  const WhiteBalanceQ12& w, const ConstIdImageView& mask,
                                  std::uint8_t* dst) const {
  const std::uint8_t* in = frame.pixel(region.x0, y);
  const std::uint8_t* fg = kMasked ? mask.row(y) + region.x0 : nullptr;
  const std::uint8_t* const lut = lut_.data();
  // W and the table index in SIMD (simd/colour_kernels.h, bit-exact with WhiteBalanceQ12 and
  // colourLutIndex), the byte table read here.
  const simd::ColourIndexFn kernel = simd::colourKernelFor(w.m.data());
  std::uint16_t binIndex[simd::kColourKernelChunk];
  const int width = region.width();
  int classified = 0;
  for (int x0 = 0; x0 < width; x0 += simd::kColourKernelChunk) {
    const int n = std::min(simd::kColourKernelChunk, width - x0);
    kernel(in + 3 * static_cast<std::size_t>(x0), static_cast<std::size_t>(n), w.m.data(), binIndex);
    for (int i = 0; i < n; ++i) {
      std::uint8_t id = lut[binIndex[i]];
      if constexpr (kMasked) id = fg[x0 + i] != 0 ? id : kBackground;
      dst[x0 + i] = id;
      classified += id != kBackground ? 1 : 0;
    }
  }
  return classified;
}

RegionClassification ColourClassifier::classifyRegion(const RgbImageView& frame,
                                                      const ImageRegion& region,
                                                      const WhiteBalanceQ12& w,
                                                      const RegionClassifyOptions& options,
                                                      IdImageView out) {
  assert(region.x0 >= 0 && region.y0 >= 0 && region.x1 <= frame.width && region.y1 <= frame.height);
  assert(region.width() <= maxRegionWidth_);
  assert(out.empty() || (out.width == region.width() && out.height == region.height()));
  const ConstIdImageView& mask = options.foreground;
  assert(mask.empty() || (mask.width == frame.width && mask.height == frame.height));
  RegionClassification result;
  if (region.empty()) return result;
  const int width = region.width(), height = region.height();
  const auto rowOf = [&](int r) { return ring_.data() + static_cast<std::size_t>(r % 3) * static_cast<std::size_t>(width); };
  const auto classifyInto = [&](int r, std::uint8_t* dst) {
    return mask.empty() ? classifyRow<false>(frame, region, region.y0 + r, w, mask, dst)
                        : classifyRow<true>(frame, region, region.y0 + r, w, mask, dst);
  };
  if (!options.denoise) {
    for (int r = 0; r < height; ++r) {
      std::uint8_t* dst = out.empty() ? ring_.data() : out.row(r);
      result.classified += classifyInto(r, dst);
    }
    result.glovePixels = result.classified;
    return result;
  }
  // A ring of three raw rows: row r + 1 is classified just before row r is filtered.
  result.classified += classifyInto(0, rowOf(0));
  for (int r = 0; r < height; ++r) {
    if (r + 1 < height) result.classified += classifyInto(r + 1, rowOf(r + 1));
    const std::uint8_t* up = r > 0 ? rowOf(r - 1) : nullptr;
    const std::uint8_t* down = r + 1 < height ? rowOf(r + 1) : nullptr;
    std::uint8_t* dst = out.empty() ? ring_.data() + 3 * static_cast<std::size_t>(width) : out.row(r);
    result.glovePixels += vision::majorityRow(up, rowOf(r), down, width, dst);
  }
  return result;
}

}  // namespace chromocap
