// Validation of HistogramLocatorConfig (§5.1); contract in histogram_locator.h.
#include "chromocap/histogram_locator.h"

#include "locate/locator_scales.h"

#include <cstdio>
#include <string>

namespace chromocap {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

Status fieldError(const std::string& field, const std::string& rule, double got) {
  return Status::error("HistogramLocatorConfig." + field + " must be " + rule + " (got " + number(got) + ")");
}

Status validateScales(const HistogramLocatorConfig& c, int width, int height) {
  if (c.scales.empty() || c.scales.size() > locate::kMaxScales) {
    return fieldError("scales", "a list of 1.." + std::to_string(locate::kMaxScales) + " window sizes",
                      static_cast<double>(c.scales.size()));
  }
  const int gridW = width / c.cellSize, gridH = height / c.cellSize;
  const int perCell = (c.cellSize / c.sampleStride) * (c.cellSize / c.sampleStride);
  for (std::size_t k = 0; k < c.scales.size(); ++k) {
    const std::string field = "scales[" + std::to_string(k) + "]";
    const float s = c.scales[k];
    if (!(s > 0.0f && s <= 1.0f)) return fieldError(field, "in (0, 1], a fraction of the frame height", s);
    if (k > 0 && !(s > c.scales[k - 1])) {
      return fieldError(field, "greater than scales[" + std::to_string(k - 1) + "] = " + number(c.scales[k - 1]), s);
    }
    const int cells = locate::windowCells(s, height, c.cellSize);
    if (cells > gridW || cells > gridH) {
      return fieldError(field, "at most " + std::to_string(std::min(gridW, gridH) * c.cellSize) +
                                   " px for a " + std::to_string(width) + "x" + std::to_string(height) +
                                   " frame, got " + std::to_string(cells * c.cellSize) + " px from",
                        s);
    }
    // The integral histogram is uint16: a window must hold fewer than 65536 samples.
    if (static_cast<long>(cells) * cells * perCell >= 65536) {
      return fieldError(field, "small enough for fewer than 65536 samples a window (raise sampleStride); " +
                                   std::to_string(cells * c.cellSize) + " px holds " +
                                   std::to_string(static_cast<long>(cells) * cells * perCell) + ", from",
                        s);
    }
  }
  return Status::ok();
}

}  // namespace

Status validateHistogramLocatorConfig(const HistogramLocatorConfig& c, int width, int height) {
  if (width < 1 || height < 1) {
    return Status::error("histogram locator: frame size must be positive (got " + std::to_string(width) + "x" +
                         std::to_string(height) + ")");
  }
  if (c.cellSize < 2 || c.cellSize > 32) return fieldError("cellSize", "in 2..32 pixels", c.cellSize);
  if (width / c.cellSize < 1 || height / c.cellSize < 1) {
    return fieldError("cellSize", "at most the frame's smaller side", c.cellSize);
  }
  if (c.sampleStride < 1 || c.cellSize % c.sampleStride != 0) {
    return fieldError("sampleStride", "a divisor of cellSize = " + std::to_string(c.cellSize), c.sampleStride);
  }
  if ((c.cellSize / c.sampleStride) * (c.cellSize / c.sampleStride) > 255) {
    return fieldError("sampleStride", "large enough for at most 255 samples a cell", c.sampleStride);
  }
  if (!(c.peakCap > 0.0f && c.peakCap <= 1.0f)) return fieldError("peakCap", "in (0, 1]", c.peakCap);
  if (!(c.sigmaFraction > 0.0f && c.sigmaFraction <= 1.0f)) {
    return fieldError("sigmaFraction", "in (0, 1]", c.sigmaFraction);
  }
  if (c.minIntensitySum < 0 || c.minIntensitySum > 765) {
    return fieldError("minIntensitySum", "in 0..765 (r + g + b)", c.minIntensitySum);
  }
  if (c.clipLevel < 1 || c.clipLevel > 256) return fieldError("clipLevel", "in 1..256 (256: never)", c.clipLevel);
  if (!(c.minUniformity >= 0.0f && c.minUniformity < 1.0f)) {
    return fieldError("minUniformity", "in [0, 1)", c.minUniformity);
  }
  if (!(c.fullUniformity > c.minUniformity && c.fullUniformity <= 1.0f)) {
    return fieldError("fullUniformity", "in (minUniformity, 1]", c.fullUniformity);
  }
  return validateScales(c, width, height);
}

}  // namespace chromocap
