// §5.3.3 pose-assisted colour classification; contract and choices in the header.
#include "chromocap/pose_assisted_classifier.h"

#include "chromocap/colour_classifier.h"
#include "simd/colour_kernels.h"

#include <Eigen/LU>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <string>

namespace chromocap {
namespace {

constexpr int kBins = 1 << kColourLutBits;
constexpr int kScoreOne = 16;  // scores and distances in 1/16 sigma

}  // namespace

Status validatePoseAssistedConfig(const PoseAssistedConfig& c) {
  if (!std::isfinite(c.priorGain) || c.priorGain < 0.0f) {
    return Status::error("PoseAssistedConfig.priorGain must be finite and >= 0, got " + std::to_string(c.priorGain));
  }
  if (!std::isfinite(c.threshold) || c.threshold <= 0.0f || c.threshold * kScoreOne > 255.0f) {
    return Status::error("PoseAssistedConfig.threshold must be in (0, 15.9], got " + std::to_string(c.threshold));
  }
  if (c.maxGridSide < 4 || c.maxGridSide > 180) {
    return Status::error("PoseAssistedConfig.maxGridSide must be in 4..180, got " + std::to_string(c.maxGridSide));
  }
  return Status::ok();
}

Result<PoseAssistedClassifier> PoseAssistedClassifier::create(const ColourModel& model,
                                                              const Garment& garment,
                                                              const PoseAssistedConfig& config) {
  if (Status s = validatePoseAssistedConfig(config); !s) return s;
  if (Status s = validateColourModel(model); !s) return Result<PoseAssistedClassifier>::error("PoseAssistedClassifier: colour model: " + s.message());
  for (int p = 0; p < kPatchCount; ++p) {
    const int c = garment.patchColour[static_cast<std::size_t>(p)];
    if (c < 1 || c > kColourCount) {
      return Result<PoseAssistedClassifier>::error("PoseAssistedClassifier: garment '" + garment.name + "' patch " +
                                                   std::to_string(p + 1) + " has colour " + std::to_string(c) +
                                                   ", expected 1.." + std::to_string(kColourCount));
    }
  }
  return PoseAssistedClassifier(model, garment, config);
}

PoseAssistedClassifier::PoseAssistedClassifier(const ColourModel& model, const Garment& garment,
                                               const PoseAssistedConfig& config)
    : config_(config),
      distanceLut_(static_cast<std::size_t>(kBins) * kBins * kBins * kColourCount),
      candidates_(static_cast<std::size_t>(kBins) * kBins * kBins, 0),
      sqrtQ8_(2 * static_cast<std::size_t>(config.maxGridSide - 1) * static_cast<std::size_t>(config.maxGridSide - 1) + 1),
      transform_(config.maxGridSide),
      sites_(static_cast<std::size_t>(kColourCount) * static_cast<std::size_t>(config.maxGridSide) * static_cast<std::size_t>(config.maxGridSide)),
      squared_(sites_.size()),
      labels_(sites_.size()) {
  for (int p = 0; p < kPatchCount; ++p) patchColour_[static_cast<std::size_t>(p + 1)] = garment.patchColour[static_cast<std::size_t>(p)];
  std::array<Mat3f, kColourCount> precision;
  for (std::size_t k = 0; k < precision.size(); ++k) precision[k] = model.colours[k].covariance.inverse();
  // The distance table, evaluated at each bin's representative value (as ColourClassifier).
  std::uint8_t* out = distanceLut_.data();
  for (int r = 0; r < kBins; ++r) {
    for (int g = 0; g < kBins; ++g) {
      for (int b = 0; b < kBins; ++b) {
        const Vec3f v(static_cast<float>(r * kColourLutBinWidth + kColourLutBinWidth / 2),
                      static_cast<float>(g * kColourLutBinWidth + kColourLutBinWidth / 2),
                      static_cast<float>(b * kColourLutBinWidth + kColourLutBinWidth / 2));
        for (std::size_t k = 0; k < precision.size(); ++k) {
          // Written out rather than Eigen's dot(), whose vectorised summation order differs
          // between SSE and NEON: the table must be the same bytes on every architecture.
          const Mat3f& p = precision[k];
          const float dx = v.x() - model.colours[k].mean.x(), dy = v.y() - model.colours[k].mean.y(),
                      dz = v.z() - model.colours[k].mean.z();
          const float q = std::max(p(0, 0) * dx * dx + p(1, 1) * dy * dy + p(2, 2) * dz * dz +
                                       (p(0, 1) + p(1, 0)) * dx * dy + (p(0, 2) + p(2, 0)) * dx * dz +
                                       (p(1, 2) + p(2, 1)) * dy * dz,
                                   0.0f);
          *out++ = static_cast<std::uint8_t>(std::min(std::lround(std::sqrt(q) * kScoreOne), 255l));
        }
      }
    }
  }
  const int limit = static_cast<int>(std::lround(config.threshold * kScoreOne));
  for (std::size_t bin = 0; bin < candidates_.size(); ++bin) {
    const std::uint8_t* m = distanceLut_.data() + bin * kColourCount;
    std::uint16_t bits = 0;
    for (int k = 0; k < kColourCount; ++k) bits |= static_cast<std::uint16_t>(m[k] < limit ? 1u << k : 0u);
    candidates_[bin] = bits;
  }
  for (std::size_t i = 0; i < sqrtQ8_.size(); ++i) {
    sqrtQ8_[i] = static_cast<std::uint32_t>(std::floor(std::sqrt(static_cast<double>(i) * 65536.0)));
  }
}

const std::uint8_t* PoseAssistedClassifier::distances(const std::uint8_t* balancedRgb) const {
  return distanceLut_.data() + colourLutIndex(balancedRgb) * kColourCount;
}

void PoseAssistedClassifier::buildSites(const PoseAssistedInput& in, int cell, int gw, int gh) {
  const std::size_t n = static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh);
  std::fill(sites_.begin(), sites_.begin() + static_cast<std::ptrdiff_t>(n * kColourCount), std::uint8_t{0});
  present_.fill(false);
  // Locals: the byte stores into sites_ may alias a member.
  int sx0 = gw, sy0 = gh, sx1 = -1, sy1 = -1;
  for (int r = 0; r < in.region.height(); ++r) {
    const std::uint8_t* row = in.predicted.row(in.region.y0 + r) + in.region.x0;
    const std::size_t cellRow = static_cast<std::size_t>(r / cell) * static_cast<std::size_t>(gw);
    for (int x = 0, cx = 0, left = cell; x < in.region.width(); ++x) {
      const std::uint8_t p = row[x];
      if (p != 0 && p <= kPatchCount) {
        const std::size_t k = patchColour_[p] - 1u;
        sites_[k * n + cellRow + static_cast<std::size_t>(cx)] = p;
        present_[k] = true;
        sx0 = std::min(sx0, cx);
        sx1 = std::max(sx1, cx);
        sy1 = r / cell;
        if (sy0 > sy1) sy0 = sy1;
      }
      if (--left == 0) {
        left = cell;
        ++cx;
      }
    }
  }
  siteCells_ = {sx0, sy0, sx1, sy1};
  for (std::size_t k = 0; k < static_cast<std::size_t>(kColourCount); ++k) {
    if (present_[k]) transform_.compute(sites_.data() + k * n, gw, gh, squared_.data() + k * n, labels_.data() + k * n);
  }
}

// The pixels (region coordinates) where some colour can still score below T. A pixel whose cell
// lies more than R cells (in x or y) from every site cell is at least R + 1 cells from each, so
// its prior is at least floor((R + 1) gain / 256) (sqrtQ8 >= 256 (R + 1)); R = ceil(256 limit
// / gain) makes that >= limit, and the Mahalanobis term only adds. Without a prior (gain 0)
// every pixel is reachable.
ImageRegion PoseAssistedClassifier::reachable(std::uint64_t gain, int limit, int cell, int width,
                                              int height) const {
  if (siteCells_.x1 < 0) return {};  // no colour predicted in the region: nothing is classified
  if (gain == 0) return ImageRegion::whole(width, height);
  const std::uint64_t cells = (256u * static_cast<std::uint64_t>(limit) + gain - 1) / gain;
  const int rcells = static_cast<int>(std::min<std::uint64_t>(cells, 1u << 16));
  const auto px = [&](int c) { return static_cast<int>(std::clamp<std::int64_t>(std::int64_t{c} * cell, 0, 1 << 30)); };
  return ImageRegion{px(siteCells_.x0 - rcells), px(siteCells_.y0 - rcells), px(siteCells_.x1 + rcells + 1),
                     px(siteCells_.y1 + rcells + 1)}
      .clippedTo(width, height);
}

PoseAssistedStats PoseAssistedClassifier::classify(const PoseAssistedInput& in, const PoseAssistedOutput& out) {
  const ImageRegion& region = in.region;
  assert(region.x0 >= 0 && region.y0 >= 0 && region.x1 <= in.frame.width && region.y1 <= in.frame.height);
  assert(in.predicted.width == in.frame.width && in.predicted.height == in.frame.height);
  assert(in.foreground.empty() || (in.foreground.width == in.frame.width && in.foreground.height == in.frame.height));
  assert(out.colours.width == region.width() && out.colours.height == region.height());
  assert(out.patches.width == region.width() && out.patches.height == region.height());
  assert(in.cropScale > 0.0f);
  PoseAssistedStats stats;
  if (region.empty()) return stats;
  const int side = std::max(region.width(), region.height());
  const int cell = (side + config_.maxGridSide - 1) / config_.maxGridSide;
  const int gw = (region.width() + cell - 1) / cell, gh = (region.height() + cell - 1) / cell;
  stats.cellSize = cell;
  stats.gridWidth = gw;
  stats.gridHeight = gh;
  buildSites(in, cell, gw, gh);
  for (const bool p : present_) stats.predictedColours += p ? 1 : 0;

  // prior(D2) = C c sqrt(D2) in 1/16 sigma = (sqrtQ8[D2] * gain + 2^15) >> 16.
  const double c = static_cast<double>(config_.priorGain) / static_cast<double>(std::max(in.cropScale, 1e-3f));
  const auto gain = static_cast<std::uint64_t>(std::llround(std::min(c * cell * 4096.0, 1e9)));
  const int limit = static_cast<int>(std::lround(config_.threshold * kScoreOne));
  const std::size_t n = static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh);
  const bool masked = !in.foreground.empty();
  const ImageRegion reach = reachable(gain, limit, cell, region.width(), region.height());
  // Locals: the byte stores below may alias any member.
  const simd::ColourIndexFn kernel = simd::colourKernelFor(in.whiteBalance.m.data());
  std::uint16_t binIndex[simd::kColourKernelChunk];
  const std::uint8_t* const lut = distanceLut_.data();
  const std::uint16_t* const squared = squared_.data();
  const std::uint8_t* const labels = labels_.data();
  const std::uint32_t* const sqrtQ8 = sqrtQ8_.data();
  const std::uint16_t* const candidates = candidates_.data();
  unsigned presentBits = 0;
  for (int k = 0; k < kColourCount; ++k) presentBits |= present_[static_cast<std::size_t>(k)] ? 1u << k : 0u;
  for (int r = 0; r < region.height(); ++r) {
    std::uint8_t* colours = out.colours.row(r);
    std::uint8_t* patches = out.patches.row(r);
    // Outside `reach` no colour can score below T: background without a look.
    const bool rowIn = r >= reach.y0 && r < reach.y1;
    const int xa = rowIn ? reach.x0 : region.width(), xb = rowIn ? reach.x1 : region.width();
    std::fill(colours, colours + xa, kBackground);
    std::fill(patches, patches + xa, std::uint8_t{0});
    std::fill(colours + xb, colours + region.width(), kBackground);
    std::fill(patches + xb, patches + region.width(), std::uint8_t{0});
    const std::uint8_t* px = in.frame.pixel(region.x0 + xa, region.y0 + r);
    const std::uint8_t* fg = masked ? in.foreground.row(region.y0 + r) + region.x0 : nullptr;
    const std::size_t cellRow = static_cast<std::size_t>(r / cell) * static_cast<std::size_t>(gw);
    std::size_t at = cellRow + static_cast<std::size_t>(xa / cell);
    const std::uint16_t* bins = binIndex;
    for (int x = xa, left = cell - xa % cell, chunk = 0; x < xb; ++x) {
      if (chunk == 0) {  // W and the table bins of the next pixels (simd/colour_kernels.h)
        chunk = std::min(simd::kColourKernelChunk, xb - x);
        kernel(px + 3 * static_cast<std::size_t>(x - xa), static_cast<std::size_t>(chunk), in.whiteBalance.m.data(), binIndex);
        bins = binIndex;
      }
      --chunk;
      const std::size_t bin = *bins++;
      if (left == 0) {
        left = cell;
        ++at;
      }
      --left;
      std::uint8_t colour = kBackground, patch = 0;
      if (!masked || fg[x] != 0) {
        const std::uint8_t* m = lut + bin * kColourCount;
        int best = limit;
        // Only predicted colours whose distance alone is below T, in increasing id (ties keep
        // the lower one); most pixels of the region have none and cost one table read.
        for (unsigned open = candidates[bin] & presentBits; open != 0; open &= open - 1) {
          const auto k = static_cast<std::size_t>(std::countr_zero(open));
          if (m[k] >= best) continue;  // the prior is >= 0
          const std::size_t i = k * n + at;
          const int score = m[k] + static_cast<int>(std::min<std::uint64_t>((sqrtQ8[squared[i]] * gain + (1u << 15)) >> 16, 0xFFFF));
          if (score < best) {
            best = score;
            colour = static_cast<std::uint8_t>(k + 1);
            patch = labels[i];
          }
        }
      }
      colours[x] = colour;
      patches[x] = patch;
      stats.classified += colour != kBackground ? 1 : 0;
    }
  }
  return stats;
}

}  // namespace chromocap
