// §5.3.1 recovery and §5.3.5 white balance for the next frame; contract in the header.
#include "chromocap/white_balance_tracker.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace chromocap {

Status validateWhiteBalanceTrackerConfig(const WhiteBalanceTrackerConfig& c) {
  const auto bad = [](const char* field, const std::string& want, const std::string& got) {
    return Status::error(std::string("WhiteBalanceTrackerConfig.") + field + " must be " + want + ", got " + got);
  };
  if (c.cacheCapacity < 1 || c.cacheCapacity > 256) return bad("cacheCapacity", "in 1..256", std::to_string(c.cacheCapacity));
  if (!std::isfinite(c.cacheDistance) || c.cacheDistance < 0.0f) return bad("cacheDistance", "finite and >= 0", std::to_string(c.cacheDistance));
  if (!(c.recoveryFraction >= 0.0f && c.recoveryFraction <= 1.0f)) return bad("recoveryFraction", "in [0, 1]", std::to_string(c.recoveryFraction));
  if (c.minColours < 3 || c.minColours > kColourCount) return bad("minColours", "in 3..10", std::to_string(c.minColours));
  if (c.minPatchPixels < 1) return bad("minPatchPixels", ">= 1", std::to_string(c.minPatchPixels));
  return Status::ok();
}

Result<WhiteBalanceTracker> WhiteBalanceTracker::create(const ColourModel& model, const Garment& garment,
                                                        const Mat3f& initial,
                                                        const WhiteBalanceTrackerConfig& config) {
  if (Status s = validateWhiteBalanceTrackerConfig(config); !s) return s;
  if (!initial.allFinite()) return Result<WhiteBalanceTracker>::error("WhiteBalanceTracker: the initial white balance is not finite");
  for (int p = 0; p < kPatchCount; ++p) {
    const int c = garment.patchColour[static_cast<std::size_t>(p)];
    if (c < 1 || c > kColourCount) {
      return Result<WhiteBalanceTracker>::error("WhiteBalanceTracker: garment '" + garment.name + "' patch " +
                                                std::to_string(p + 1) + " has colour " + std::to_string(c));
    }
  }
  return WhiteBalanceTracker(model, garment, initial, config);
}

WhiteBalanceTracker::WhiteBalanceTracker(const ColourModel& model, const Garment& garment,
                                         const Mat3f& initial, const WhiteBalanceTrackerConfig& config)
    : config_(config), cache_(static_cast<std::size_t>(config.cacheCapacity), Mat3f::Identity()) {
  for (std::size_t k = 0; k < modelMean_.size(); ++k) modelMean_[k] = model.colours[k].mean;
  for (int p = 0; p < kPatchCount; ++p) patchColour_[static_cast<std::size_t>(p + 1)] = garment.patchColour[static_cast<std::size_t>(p)];
  setCurrent(initial);
  addReference(initial);
}

void WhiteBalanceTracker::restart(const Mat3f& initial) {
  cacheCount_ = 0;
  cacheNext_ = 1;
  setCurrent(initial);
  addReference(initial);
}

void WhiteBalanceTracker::setCurrent(const Mat3f& w) {
  w_ = w;
  wQ12_ = WhiteBalanceQ12::fromMatrix(w);
}

bool WhiteBalanceTracker::addReference(const Mat3f& w) {
  float nearest = INFINITY;
  for (int i = 0; i < cacheCount_; ++i) nearest = std::min(nearest, (cache_[static_cast<std::size_t>(i)] - w).norm());
  if (cacheCount_ > 0 && !(nearest > config_.cacheDistance)) return false;
  if (cacheCount_ < config_.cacheCapacity) {
    cache_[static_cast<std::size_t>(cacheCount_++)] = w;
    return true;
  }
  // Full: the oldest learnt reference goes; slot 0, the initial W, stays (header).
  if (config_.cacheCapacity < 2) return false;
  cache_[static_cast<std::size_t>(cacheNext_)] = w;
  cacheNext_ = cacheNext_ + 1 < config_.cacheCapacity ? cacheNext_ + 1 : 1;
  return true;
}

WhiteBalanceClassification WhiteBalanceTracker::classify(ColourClassifier& classifier, const RgbImageView& frame,
                                                         const ImageRegion& region,
                                                         const RegionClassifyOptions& options,
                                                         int expectedGlovePixels, IdImageView out,
                                                         int minGlovePixels) {
  WhiteBalanceClassification result;
  result.classification = classifier.classifyRegion(frame, region, wQ12_, options, out);
  const double needed = std::max(static_cast<double>(config_.recoveryFraction) * std::max(expectedGlovePixels, 0),
                                 static_cast<double>(minGlovePixels));
  if (static_cast<double>(result.classification.glovePixels) >= needed) return result;
  result.searched = true;
  int best = result.classification.glovePixels, bestIndex = -1;
  for (int i = 0; i < cacheCount_; ++i) {
    const WhiteBalanceQ12 candidate = WhiteBalanceQ12::fromMatrix(cache_[static_cast<std::size_t>(i)]);
    if (candidate == wQ12_) continue;
    const int n = classifier.classifyRegion(frame, region, candidate, options, {}).glovePixels;
    if (n > best) {
      best = n;
      bestIndex = i;
    }
  }
  if (bestIndex < 0) return result;
  setCurrent(cache_[static_cast<std::size_t>(bestIndex)]);
  result.switched = true;
  result.classification = classifier.classifyRegion(frame, region, wQ12_, options, out);
  return result;
}

void WhiteBalanceTracker::accumulate(const RgbImageView& frame, const ImageRegion& region,
                                     ConstIdImageView posePatches, ConstIdImageView refinedColours) {
  for (auto& s : sumAll_) s = {};
  for (auto& s : sumAgree_) s = {};
  countAll_.fill(0);
  countAgree_.fill(0);
  const bool refined = !refinedColours.empty();
  for (int r = 0; r < region.height(); ++r) {
    const std::uint8_t* px = frame.pixel(region.x0, region.y0 + r);
    const std::uint8_t* patch = posePatches.row(region.y0 + r) + region.x0;
    const std::uint8_t* colour = refined ? refinedColours.row(r) : nullptr;
    for (int x = 0; x < region.width(); ++x, px += 3) {
      const std::uint8_t p = patch[x];
      if (p == 0 || p > kPatchCount) continue;
      auto& s = sumAll_[p];
      s[0] += px[0];
      s[1] += px[1];
      s[2] += px[2];
      ++countAll_[p];
      if (refined && colour[x] == patchColour_[p]) {
        auto& a = sumAgree_[p];
        a[0] += px[0];
        a[1] += px[1];
        a[2] += px[2];
        ++countAgree_[p];
      }
    }
  }
}

WhiteBalanceUpdate WhiteBalanceTracker::update(const RgbImageView& frame, const ImageRegion& region,
                                               ConstIdImageView posePatches, ConstIdImageView refinedColours) {
  assert(posePatches.width == frame.width && posePatches.height == frame.height);
  assert(refinedColours.empty() || (refinedColours.width == region.width() && refinedColours.height == region.height()));
  WhiteBalanceUpdate result;
  if (region.empty()) return result;
  accumulate(frame, region, posePatches, refinedColours);
  std::array<Vec3f, kPatchCount> observed, model;
  std::array<float, kPatchCount> weights;
  // Pairs from one selection of pixels; returns the number of colours they cover.
  const auto collect = [&](const auto& sums, const auto& counts, std::size_t& n, int& pixels) {
    std::array<bool, kColourCount + 1> seen{};
    int colours = 0;
    n = 0;
    pixels = 0;
    for (int p = 1; p <= kPatchCount; ++p) {
      const std::uint32_t c = counts[static_cast<std::size_t>(p)];
      if (c < static_cast<std::uint32_t>(config_.minPatchPixels)) continue;
      const auto& s = sums[static_cast<std::size_t>(p)];
      const double inv = 1.0 / c;
      observed[n] = Vec3f(static_cast<float>(s[0] * inv), static_cast<float>(s[1] * inv), static_cast<float>(s[2] * inv));
      const std::uint8_t colour = patchColour_[static_cast<std::size_t>(p)];
      model[n] = modelMean_[colour - 1u];
      weights[n] = static_cast<float>(c);
      ++n;
      pixels += static_cast<int>(c);
      colours += seen[colour] ? 0 : 1;
      seen[colour] = true;
    }
    return colours;
  };
  std::size_t n = 0;
  int pixels = 0;
  int colours = 0;
  if (config_.preferAgreeingPixels && !refinedColours.empty()) {
    colours = collect(sumAgree_, countAgree_, n, pixels);
    result.agreeing = colours >= config_.minColours;
  }
  if (!result.agreeing) colours = collect(sumAll_, countAll_, n, pixels);
  result.colours = colours;
  result.pixels = pixels;
  if (colours < config_.minColours) return result;
  Mat3f estimate = w_;
  if (!solveWhiteBalance(std::span<const Vec3f>(observed.data(), n), std::span<const Vec3f>(model.data(), n),
                         std::span<const float>(weights.data(), n), estimate)) {
    return result;
  }
  setCurrent(estimate);
  result.updated = true;
  result.cached = addReference(estimate);
  return result;
}

}  // namespace chromocap
