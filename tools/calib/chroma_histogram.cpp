#include "chroma_histogram.h"

#include <algorithm>
#include <cmath>

namespace chromocap::calib {

Vec2f chromaOf(const Vec3f& rgb) {
  const float s = rgb.sum();
  if (s <= 0.0f) return Vec2f(1.0f / 3, 1.0f / 3);
  return Vec2f(rgb.x() / s, rgb.y() / s);
}

ChromaHistogram::ChromaHistogram(const RgbImageView& image, const ImageRegion& region, int minSum, float sigma,
                                 const Mat3f& w)
    : bins_(static_cast<std::size_t>(kChromaBins) * kChromaBins, 0.0f) {
  const ImageRegion r = region.clippedTo(image.width, image.height);
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] + p[1] + p[2] < minSum) continue;
      const Vec2f c = chromaOf((w * Vec3f(p[0], p[1], p[2])).cwiseMax(0.0f));
      const int br = std::min(kChromaBins - 1, static_cast<int>(c.x() * kChromaBins));
      const int bg = std::min(kChromaBins - 1, static_cast<int>(c.y() * kChromaBins));
      bins_[static_cast<std::size_t>(bg) * kChromaBins + br] += 1.0f;
      ++counted_;
    }
  }
  if (counted_ > 0) {
    for (float& b : bins_) b /= static_cast<float>(counted_);
  }
  if (sigma <= 0.0f) return;
  // Separable Gaussian, truncated at 3 sigma; zero outside the histogram.
  const int radius = static_cast<int>(std::ceil(3.0f * sigma));
  std::vector<float> kernel(static_cast<std::size_t>(2 * radius + 1));
  float total = 0;
  for (int i = -radius; i <= radius; ++i) total += kernel[static_cast<std::size_t>(i + radius)] = std::exp(-0.5f * i * i / (sigma * sigma));
  for (float& k : kernel) k /= total;
  std::vector<float> tmp(bins_.size(), 0.0f);
  for (int g = 0; g < kChromaBins; ++g)
    for (int rr = 0; rr < kChromaBins; ++rr)
      for (int i = -radius; i <= radius; ++i)
        if (rr + i >= 0 && rr + i < kChromaBins)
          tmp[static_cast<std::size_t>(g) * kChromaBins + rr] += kernel[static_cast<std::size_t>(i + radius)] * at(rr + i, g);
  std::fill(bins_.begin(), bins_.end(), 0.0f);
  for (int g = 0; g < kChromaBins; ++g)
    for (int rr = 0; rr < kChromaBins; ++rr)
      for (int i = -radius; i <= radius; ++i)
        if (g + i >= 0 && g + i < kChromaBins)
          bins_[static_cast<std::size_t>(g) * kChromaBins + rr] +=
              kernel[static_cast<std::size_t>(i + radius)] * tmp[static_cast<std::size_t>(g + i) * kChromaBins + rr];
}

std::vector<ChromaPeak> ChromaHistogram::peaks(float minHeight, int maxPeaks) const {
  std::vector<ChromaPeak> out;
  for (int g = 0; g < kChromaBins; ++g) {
    for (int r = 0; r < kChromaBins; ++r) {
      const float v = at(r, g);
      if (v < minHeight) continue;
      bool isMax = true;
      float w = 0;
      Vec2f centroid = Vec2f::Zero();
      for (int dg = -1; dg <= 1; ++dg) {
        for (int dr = -1; dr <= 1; ++dr) {
          const int rr = r + dr, gg = g + dg;
          if (rr < 0 || gg < 0 || rr >= kChromaBins || gg >= kChromaBins) continue;
          const float n = at(rr, gg);
          // Ties break toward the earlier bin so a flat top yields one peak.
          if (n > v || (n == v && (dg < 0 || (dg == 0 && dr < 0)))) isMax = false;
          w += n;
          centroid += n * Vec2f((rr + 0.5f) / kChromaBins, (gg + 0.5f) / kChromaBins);
        }
      }
      if (isMax) out.push_back({centroid / w, v});
    }
  }
  std::sort(out.begin(), out.end(), [](const ChromaPeak& a, const ChromaPeak& b) { return a.height > b.height; });
  if (static_cast<int>(out.size()) > maxPeaks) out.resize(static_cast<std::size_t>(maxPeaks));
  return out;
}

}  // namespace chromocap::calib
