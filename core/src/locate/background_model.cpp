// Running-average background model (§5.1); contract in background_model.h.
#include "chromocap/background_model.h"

#include "chromocap/io.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace chromocap {
namespace {

constexpr int kVarianceQ = 4;
constexpr std::uint32_t kVarianceMax = 65535;

Status fieldError(const char* field, const char* rule, double got) {
  return Status::error(std::string("BackgroundModelConfig.") + field + " must be " + rule + " (got " +
                       std::to_string(got) + ")");
}

// D = sum_c (x_c - mean_c)^2 in px^2 Q4, saturated to uint16.
std::uint32_t distanceQ4(const std::uint8_t* rgb, const std::uint16_t* mean) {
  std::int64_t d = 0;
  for (int c = 0; c < 3; ++c) {
    const std::int64_t diff = (static_cast<std::int64_t>(rgb[c]) << 8) - mean[c];  // Q8
    d += diff * diff;                                                               // Q16
  }
  return static_cast<std::uint32_t>(std::min<std::int64_t>(d >> (16 - kVarianceQ), kVarianceMax));
}

}  // namespace

Status validateBackgroundModelConfig(const BackgroundModelConfig& c) {
  if (c.learningShift < 0 || c.learningShift > 15) return fieldError("learningShift", "in 0..15", c.learningShift);
  if (!(c.threshold > 0.0f && c.threshold <= 100.0f)) return fieldError("threshold", "in (0, 100]", c.threshold);
  if (c.minVariance < 1 || c.minVariance > 4095) return fieldError("minVariance", "in 1..4095 px^2", c.minVariance);
  if (c.initialVariance < 1 || c.initialVariance > 4095) {
    return fieldError("initialVariance", "in 1..4095 px^2", c.initialVariance);
  }
  if (c.learnUpdates < 1 || c.learnUpdates > 255) return fieldError("learnUpdates", "in 1..255", c.learnUpdates);
  return Status::ok();
}

Result<BackgroundModel> BackgroundModel::create(const BackgroundModelConfig& config, int width, int height) {
  if (Status s = validateBackgroundModelConfig(config); !s) return s;
  if (width < 1 || height < 1) {
    return Status::error("background model: frame size must be positive (got " + std::to_string(width) + "x" +
                         std::to_string(height) + ")");
  }
  BackgroundModel m;
  m.config_ = config;
  m.width_ = width;
  m.height_ = height;
  m.thresholdSquaredQ8_ = static_cast<std::uint64_t>(
      std::llround(static_cast<double>(config.threshold) * static_cast<double>(config.threshold) * 256.0));
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  m.mean_.assign(3 * pixels, 0);
  m.variance_.assign(pixels, static_cast<std::uint16_t>(config.initialVariance << kVarianceQ));
  m.age_.assign(pixels, 0);
  return m;
}

void BackgroundModel::forget() {
  std::fill(age_.begin(), age_.end(), std::uint8_t{0});
  initialised_ = false;
}

// One pixel: the first sight (or a disagreement before it is known) starts it afresh; else
// the running averages of mean and variance.
void BackgroundModel::learn(const std::uint8_t* rgb, std::size_t at) {
  std::uint16_t* mean = mean_.data() + 3 * at;
  std::uint8_t& age = age_[at];
  if (age == 0 || (age < config_.learnUpdates && isForeground(rgb, at))) {
    for (int c = 0; c < 3; ++c) mean[c] = static_cast<std::uint16_t>(rgb[c] << 8);
    variance_[at] = static_cast<std::uint16_t>(config_.initialVariance << kVarianceQ);
    age = 1;
    return;
  }
  const int k = config_.learningShift;
  const std::int32_t d = static_cast<std::int32_t>(distanceQ4(rgb, mean));
  std::int32_t v = variance_[at];
  v += (d - v) >> k;  // C++20: >> of a negative value is arithmetic
  variance_[at] = static_cast<std::uint16_t>(v);
  for (int c = 0; c < 3; ++c) {
    std::int32_t m = mean[c];
    m += ((static_cast<std::int32_t>(rgb[c]) << 8) - m) >> k;
    mean[c] = static_cast<std::uint16_t>(m);
  }
  if (age < config_.learnUpdates) ++age;
}

int BackgroundModel::update(const RgbImageView& frame, const ImageRegion& freeze, int firstRow, int rowStride) {
  if (frame.width != width_ || frame.height != height_ || rowStride < 1) return kErrInvalid;
  const ImageRegion frozen = freeze.clippedTo(width_, height_);
  for (int y = std::max(firstRow, 0); y < height_; y += rowStride) {
    const std::uint8_t* row = frame.row(y);
    const bool rowFrozen = !frozen.empty() && y >= frozen.y0 && y < frozen.y1;
    const std::size_t rowAt = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
    for (int x = 0; x < width_; ++x) {
      if (rowFrozen && x >= frozen.x0 && x < frozen.x1) continue;
      learn(row + 3 * x, rowAt + static_cast<std::size_t>(x));
    }
  }
  initialised_ = true;
  return 0;
}

bool BackgroundModel::isForeground(const std::uint8_t* rgb, std::size_t at) const {
  const std::uint64_t d = distanceQ4(rgb, mean_.data() + 3 * at);
  const std::uint64_t floor = static_cast<std::uint64_t>(config_.minVariance) << kVarianceQ;
  const std::uint64_t variance = std::max<std::uint64_t>(variance_[at], floor);
  return (d << 8) > thresholdSquaredQ8_ * variance;
}

int BackgroundModel::foreground(const RgbImageView& frame, const ImageRegion& region, IdImageView mask) const {
  if (frame.width != width_ || frame.height != height_) return kErrInvalid;
  if (mask.width != width_ || mask.height != height_) return kErrInvalid;
  const ImageRegion r = region.clippedTo(width_, height_);
  if (r.empty()) return 0;
  for (int y = r.y0; y < r.y1; ++y) {
    const std::uint8_t* row = frame.row(y);
    std::uint8_t* out = mask.row(y);
    for (int x = r.x0; x < r.x1; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
      out[x] = age_[at] < config_.learnUpdates || isForeground(row + 3 * x, at) ? 1 : 0;
    }
  }
  return 0;
}

}  // namespace chromocap
