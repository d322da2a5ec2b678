// §5.1 histogram-based localisation; contract and design in histogram_locator.h.
#include "chromocap/histogram_locator.h"

#include "chromocap/io.h"
#include "locate/chroma_bins.h"
#include "locate/locator_scales.h"
#include "locate/uniformity_weight.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace chromocap {

using locate::kNonColourful;

namespace {

constexpr int kCellSlots = kChromaBins + 1;  // a cell row's histograms keep a slot for "none"

std::int64_t q16(float v) { return std::llround(static_cast<double>(v) * 65536.0); }

}  // namespace

Result<HistogramLocator> HistogramLocator::create(const HistogramLocatorConfig& config, int width, int height) {
  if (Status s = validateHistogramLocatorConfig(config, width, height); !s) return s;
  HistogramLocator l;
  l.config_ = config;
  l.width_ = width;
  l.height_ = height;
  l.gridW_ = width / config.cellSize;
  l.gridH_ = height / config.cellSize;
  const int perCell = (config.cellSize / config.sampleStride) * (config.cellSize / config.sampleStride);
  std::size_t windows = 0;
  for (const float s : config.scales) {
    const int n = locate::windowCells(s, height, config.cellSize);
    if (!l.scaleCells_.empty() && l.scaleCells_.back() == n) continue;  // rounded to the same side
    l.scaleCells_.push_back(n);
    const auto samples = static_cast<std::uint32_t>(n * n * perCell);
    l.samplesPerWindow_.push_back(samples);
    l.peakCount_.push_back(static_cast<std::uint16_t>((q16(config.peakCap) * samples + 32768) >> 16));
    windows += static_cast<std::size_t>(l.gridW_ - n + 1) * static_cast<std::size_t>(l.gridH_ - n + 1);
  }
  l.binTable_.assign(locate::kRgbTableSize, 0);
  locate::fillBinTable(l.binTable_, config.minIntensitySum, config.clipLevel);
  l.integral_.assign(static_cast<std::size_t>(l.gridW_ + 1) * static_cast<std::size_t>(l.gridH_ + 1) * kChromaBins, 0);
  l.rowCells_.assign(static_cast<std::size_t>(l.gridW_) * kCellSlots, 0);
  l.uniformity_.assign(windows, 0);
  l.weight_.assign(windows, 0);
  // Doubled window centres run to 2 grid + n - 1 < 3 grid cells; mode blocks cover them.
  l.modeW_ = (2 * l.gridW_ + 2 * kModeBin - 1) / (2 * kModeBin) + 1;
  l.modeH_ = (2 * l.gridH_ + 2 * kModeBin - 1) / (2 * kModeBin) + 1;
  l.modeRadius_ = std::max(1, (l.scaleCells_.front() + kModeBin - 1) / kModeBin / 2);
  l.modeMass_.assign(static_cast<std::size_t>(l.modeW_) * static_cast<std::size_t>(l.modeH_), 0);
  return l;
}

int HistogramLocator::binOf(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
  const std::uint8_t p[3] = {r, g, b};
  return binTable_[locate::rgbIndex(p)];
}

// One pass over the sampled pixels of the region, one cell row at a time: the row's cell
// histograms, then the integral's next row of corners (corner (0, *) and (*, 0) stay zero).
void HistogramLocator::buildIntegral(const RgbImageView& frame, ConstIdImageView foreground) {
  const int cell = config_.cellSize, stride = config_.sampleStride;
  const std::size_t cornerRow = static_cast<std::size_t>(rw_ + 1) * kChromaBins;
  std::fill_n(integral_.begin(), cornerRow, std::uint16_t{0});
  const std::uint8_t* table = binTable_.data();
  for (int cy = 0; cy < rh_; ++cy) {
    std::uint8_t* cells = rowCells_.data();
    std::fill_n(cells, static_cast<std::size_t>(rw_) * kCellSlots, std::uint8_t{0});
    const int py0 = (ry0_ + cy) * cell;
    for (int py = py0; py < py0 + cell; py += stride) {
      const std::uint8_t* row = frame.row(py);
      const std::uint8_t* mask = foreground.empty() ? nullptr : foreground.row(py);
      for (int cx = 0; cx < rw_; ++cx) {
        std::uint8_t* hist = cells + static_cast<std::size_t>(cx) * kCellSlots;
        const int px0 = (rx0_ + cx) * cell;
        for (int px = px0; px < px0 + cell; px += stride) {
          const std::uint8_t bin = table[locate::rgbIndex(row + 3 * px)];
          ++hist[mask != nullptr && mask[px] == 0 ? kNonColourful : bin];
        }
      }
    }
    const std::uint16_t* above = integral_.data() + static_cast<std::size_t>(cy) * cornerRow;
    std::uint16_t* here = integral_.data() + static_cast<std::size_t>(cy + 1) * cornerRow;
    std::uint16_t running[kChromaBins] = {};
    std::fill_n(here, kChromaBins, std::uint16_t{0});
    for (int cx = 0; cx < rw_; ++cx) {
      const std::uint8_t* hist = cells + static_cast<std::size_t>(cx) * kCellSlots;
      const std::size_t at = static_cast<std::size_t>(cx + 1) * kChromaBins;
      for (int b = 0; b < kChromaBins; ++b) {
        running[b] = static_cast<std::uint16_t>(running[b] + hist[b]);
        here[at + static_cast<std::size_t>(b)] = static_cast<std::uint16_t>(above[at + static_cast<std::size_t>(b)] + running[b]);
      }
    }
  }
}

void HistogramLocator::windowCounts(int cellX, int cellY, int n, std::span<std::uint16_t, kChromaBins> counts) const {
  const int x = cellX - rx0_, y = cellY - ry0_;
  assert(x >= 0 && y >= 0 && x + n <= rw_ && y + n <= rh_);
  const std::size_t cornerRow = static_cast<std::size_t>(rw_ + 1) * kChromaBins;
  const std::uint16_t* top = integral_.data() + static_cast<std::size_t>(y) * cornerRow;
  const std::uint16_t* bottom = top + static_cast<std::size_t>(n) * cornerRow;
  const std::size_t left = static_cast<std::size_t>(x) * kChromaBins, right = left + static_cast<std::size_t>(n) * kChromaBins;
  for (std::size_t b = 0; b < kChromaBins; ++b) {
    counts[b] = static_cast<std::uint16_t>(bottom[right + b] - bottom[left + b] - top[right + b] + top[left + b]);
  }
}

namespace {

// sum_i min(c_i, cap) of one window from its four integral corners. uint16 wrap-around is
// exact: the true counts are below 65536 (checked at creation).
std::uint32_t cappedSum(const std::uint16_t* topLeft, const std::uint16_t* topRight, const std::uint16_t* bottomLeft,
                        const std::uint16_t* bottomRight, std::uint16_t cap) {
  std::uint16_t sum = 0;  // <= N < 65536
  for (int b = 0; b < kChromaBins; ++b) {
    const auto c = static_cast<std::uint16_t>(bottomRight[b] - bottomLeft[b] - topRight[b] + topLeft[b]);
    sum = static_cast<std::uint16_t>(sum + std::min(c, cap));
  }
  return sum;
}

}  // namespace

// u of every window of every scale, in Q16, in scale, row, column order.
void HistogramLocator::scoreWindows() {
  const std::size_t cornerRow = static_cast<std::size_t>(rw_ + 1) * kChromaBins;
  std::uint32_t* u = uniformity_.data();
  for (std::size_t k = 0; k < scaleCells_.size(); ++k) {
    const int n = scaleCells_[k];
    const std::uint16_t cap = peakCount_[k];
    const std::uint64_t reciprocal = (std::uint64_t{1} << 48) / samplesPerWindow_[k];  // u = sum / N in Q16
    const std::size_t span = static_cast<std::size_t>(n) * kChromaBins;
    for (int y = 0; y + n <= rh_; ++y) {
      const std::uint16_t* top = integral_.data() + static_cast<std::size_t>(y) * cornerRow;
      const std::uint16_t* bottom = top + static_cast<std::size_t>(n) * cornerRow;
      for (int x = 0; x + n <= rw_; ++x) {
        const std::size_t left = static_cast<std::size_t>(x) * kChromaBins;
        const std::uint64_t sum = cappedSum(top + left, top + left + span, bottom + left, bottom + left + span, cap);
        *u++ = static_cast<std::uint32_t>((sum * reciprocal) >> 32);
      }
    }
  }
}

namespace {

// w = exp(-((u - u_max) / sigma_u)^2) in Q16 for every window (0 beyond 4 sigma_u).
void computeWeights(std::span<const std::uint32_t> u, std::uint32_t uMax, std::uint64_t sigma,
                    std::span<std::uint32_t> weight) {
  const std::uint64_t reach = sigma * locate::kWeightSigmas;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const std::uint64_t below = uMax - u[i];
    weight[i] = below < reach ? locate::kUniformityWeight[below * locate::kWeightStepsPerSigma / sigma] : 0;
  }
}

}  // namespace

// Visits every window scored by scoreWindows, in its order, as f(cellX, cellY, n, weight):
// cell coordinates are the window's top-left cell in the frame's grid.
template <typename F>
void HistogramLocator::forEachWindow(F&& f) const {
  const std::uint32_t* w = weight_.data();
  for (const int n : scaleCells_) {
    for (int y = 0; y + n <= rh_; ++y) {
      for (int x = 0; x + n <= rw_; ++x) f(rx0_ + x, ry0_ + y, n, *w++);
    }
  }
}

// Where the weight is: window centres (in cells, times two) binned into kModeBin x kModeBin
// cell blocks, then the block whose neighbourhood of +-modeRadius_ blocks holds the most weight.
// Returns the neighbourhood in doubled cell coordinates [x0, x1] x [y0, y1].
HistogramLocator::ModeBox HistogramLocator::findMode() {
  std::fill(modeMass_.begin(), modeMass_.end(), std::uint64_t{0});
  forEachWindow([&](int cx, int cy, int n, std::uint32_t w) {
    if (w == 0) return;
    const int bx = (2 * cx + n) / (2 * kModeBin), by = (2 * cy + n) / (2 * kModeBin);
    modeMass_[static_cast<std::size_t>(by * modeW_ + bx)] += w;
  });
  std::uint64_t best = 0;
  int bestX = 0, bestY = 0;
  for (int by = 0; by < modeH_; ++by) {
    for (int bx = 0; bx < modeW_; ++bx) {
      std::uint64_t mass = 0;
      for (int y = std::max(by - modeRadius_, 0); y <= std::min(by + modeRadius_, modeH_ - 1); ++y) {
        for (int x = std::max(bx - modeRadius_, 0); x <= std::min(bx + modeRadius_, modeW_ - 1); ++x) {
          mass += modeMass_[static_cast<std::size_t>(y * modeW_ + x)];
        }
      }
      if (mass > best) {
        best = mass;
        bestX = bx;
        bestY = by;
      }
    }
  }
  return {2 * kModeBin * (bestX - modeRadius_), 2 * kModeBin * (bestY - modeRadius_),
          2 * kModeBin * (bestX + modeRadius_ + 1) - 1, 2 * kModeBin * (bestY + modeRadius_ + 1) - 1};
}

bool HistogramLocator::excluded(int cx, int cy, int n, std::span<const LocatorResult> before) const {
  const float cell = static_cast<float>(config_.cellSize);
  const float x0 = cell * static_cast<float>(cx), y0 = cell * static_cast<float>(cy);
  const float x1 = x0 + cell * static_cast<float>(n), y1 = y0 + cell * static_cast<float>(n);
  for (const LocatorResult& b : before) {
    const float h = 0.5f * b.side;
    if (x0 < b.centreX + h && x1 > b.centreX - h && y0 < b.centreY + h && y1 > b.centreY - h) return true;
  }
  return false;
}

// The §5.1 weighted average over the windows scored by scoreWindows, restricted to the
// neighbourhood of the weight's mode (see the header), leaving out the windows that overlap
// an earlier mode's window (`before`, locateModes()).
void HistogramLocator::averageWindows(LocatorResult& out, std::span<const LocatorResult> before) {
  std::size_t count = 0;
  for (const int n : scaleCells_) {
    if (n <= rw_ && n <= rh_) count += static_cast<std::size_t>(rw_ - n + 1) * static_cast<std::size_t>(rh_ - n + 1);
  }
  out = LocatorResult{};
  out.windows = static_cast<int>(count);
  if (count == 0) return;
  const std::span<std::uint32_t> u = std::span(uniformity_).first(count);
  std::uint32_t uMax = 0;
  if (before.empty()) {
    uMax = *std::max_element(u.begin(), u.end());
  } else {
    std::size_t i = 0;
    forEachWindow([&](int cx, int cy, int n, std::uint32_t) {
      if (excluded(cx, cy, n, before)) u[i] = 0;  // scored again by the next locate()
      uMax = std::max(uMax, u[i]);
      ++i;
    });
  }
  out.uMax = static_cast<float>(uMax) / 65536.0f;
  if (uMax == 0) return;
  const std::uint64_t sigma = std::max<std::uint64_t>((static_cast<std::uint64_t>(q16(config_.sigmaFraction)) * uMax) >> 16, 1);
  computeWeights(u, uMax, sigma, std::span(weight_).first(count));
  const ModeBox mode = findMode();
  const int cell = config_.cellSize;
  std::uint64_t sw = 0, sx = 0, sy = 0, ss = 0, sxx = 0, all = 0;
  int ex0 = gridW_, ey0 = gridH_, ex1 = 0, ey1 = 0;
  forEachWindow([&](int cx, int cy, int n, std::uint64_t w) {
    all += w;
    const int mx = 2 * cx + n, my = 2 * cy + n;
    if (w == 0 || mx < mode.x0 || mx > mode.x1 || my < mode.y0 || my > mode.y1) return;
    // Centres in half pixels: cells [c, c + n) span pixels [cell c, cell (c + n) - 1].
    const auto cx2 = static_cast<std::uint64_t>(2 * cell * cx + cell * n - 1);
    const auto cy2 = static_cast<std::uint64_t>(2 * cell * cy + cell * n - 1);
    sw += w;
    sx += w * cx2;
    sy += w * cy2;
    ss += w * static_cast<std::uint64_t>(cell * n);
    sxx += w * (cx2 * cx2 + cy2 * cy2);
    if (w >= locate::kUniformityWeight[locate::kWeightStepsPerSigma]) {  // within sigma_u of u_max
      ex0 = std::min(ex0, cx);
      ey0 = std::min(ey0, cy);
      ex1 = std::max(ex1, cx + n);
      ey1 = std::max(ey1, cy + n);
    }
  });
  const double total = static_cast<double>(sw);  // >= 2^16: the best window has weight 1
  const double mx = static_cast<double>(sx) / total, my = static_cast<double>(sy) / total;
  out.centreX = static_cast<float>(mx * 0.5);
  out.centreY = static_cast<float>(my * 0.5);
  out.side = static_cast<float>(static_cast<double>(ss) / total);
  const double variance = std::max(static_cast<double>(sxx) / total - (mx * mx + my * my), 0.0);
  out.spread = static_cast<float>(std::sqrt(variance) * 0.5 / static_cast<double>(out.side));
  out.extent = {ex0 * cell, ey0 * cell, ex1 * cell, ey1 * cell};
  out.modeShare = static_cast<float>(total / static_cast<double>(all));
  out.found = out.uMax >= config_.minUniformity;
  const float range = config_.fullUniformity - config_.minUniformity;
  out.confidence = std::clamp((out.uMax - config_.minUniformity) / range, 0.0f, 1.0f);
}

bool HistogramLocator::score(const RgbImageView& frame, const ImageRegion& region,
                             ConstIdImageView foreground) {
  if (frame.width != width_ || frame.height != height_) return false;
  if (!foreground.empty() && (foreground.width != width_ || foreground.height != height_)) return false;
  const ImageRegion r = region.clippedTo(width_, height_);
  const int cell = config_.cellSize;
  if (r.empty()) {
    rw_ = rh_ = 0;
    return true;
  }
  // Widen to whole cells of the frame's grid (partial cells at the far edges are not in it).
  rx0_ = std::min(r.x0 / cell, gridW_);
  ry0_ = std::min(r.y0 / cell, gridH_);
  rw_ = std::min((r.x1 + cell - 1) / cell, gridW_) - rx0_;
  rh_ = std::min((r.y1 + cell - 1) / cell, gridH_) - ry0_;
  if (rw_ > 0 && rh_ > 0) {
    buildIntegral(frame, foreground);
    scoreWindows();
  }
  return true;
}

int HistogramLocator::locate(const RgbImageView& frame, const ImageRegion& region, LocatorResult& out,
                             ConstIdImageView foreground) {
  if (!score(frame, region, foreground)) return kErrInvalid;
  averageWindows(out, {});
  return 0;
}

int HistogramLocator::locateModes(const RgbImageView& frame, const ImageRegion& region,
                                  std::span<LocatorResult> out, ConstIdImageView foreground) {
  if (!score(frame, region, foreground)) return kErrInvalid;
  int found = 0;
  for (LocatorResult& mode : out) {
    averageWindows(mode, out.first(static_cast<std::size_t>(found)));
    if (!mode.found) break;
    ++found;
  }
  return found;
}

}  // namespace chromocap
