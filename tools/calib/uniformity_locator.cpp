#include "uniformity_locator.h"

#include "chroma_histogram.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace chromocap::calib {
namespace {

constexpr int kBinsPerAxis = 10;  // 100 bins (§5.1)
constexpr int kBins = kBinsPerAxis * kBinsPerAxis;
constexpr int kCell = 3;          // the integral histogram counts every third pixel each way
constexpr int kStride = 6;        // window centres every sixth pixel (§5.1)

}  // namespace

Result<LocatedGlove> locateGloveByUniformity(const RgbImageView& image, int minSum) {
  const int cw = image.width / kCell, ch = image.height / kCell;
  if (cw < 8 || ch < 8) return Result<LocatedGlove>::error("locate: the image is too small");
  // integral[(y * (cw + 1) + x) * (kBins + 1) + b]: counts of bin b (b = kBins: all counted) in
  // cells [0, x) x [0, y).
  const std::size_t stride = kBins + 1;
  std::vector<std::int32_t> integral(static_cast<std::size_t>(cw + 1) * (ch + 1) * stride, 0);
  auto cell = [&](int x, int y) { return integral.data() + (static_cast<std::size_t>(y) * (cw + 1) + x) * stride; };
  for (int y = 0; y < ch; ++y) {
    std::array<std::int32_t, kBins + 1> row{};
    for (int x = 0; x < cw; ++x) {
      const std::uint8_t* p = image.pixel(x * kCell + 1, y * kCell + 1);
      if (p[0] + p[1] + p[2] >= minSum) {
        const Vec2f c = chromaOf(Vec3f(p[0], p[1], p[2]));
        const int br = std::min(kBinsPerAxis - 1, static_cast<int>(c.x() * kBinsPerAxis));
        const int bg = std::min(kBinsPerAxis - 1, static_cast<int>(c.y() * kBinsPerAxis));
        ++row[static_cast<std::size_t>(bg * kBinsPerAxis + br)];
        ++row[kBins];
      }
      const std::int32_t* above = cell(x + 1, y);
      std::int32_t* out = cell(x + 1, y + 1);
      for (std::size_t b = 0; b < stride; ++b) out[b] = above[b] + row[b];
    }
  }
  struct Sample {
    float x, y, s, u;
  };
  std::vector<Sample> samples;
  float uMax = 0;
  const int shortSide = std::min(image.width, image.height);
  for (int k = 0; k < 6; ++k) {
    // 25 % .. 75 % of the short side: §5.1 "the garment usually occupies a significant portion of
    // the screen", and smaller windows would find a Rubik's cube as uniform as the glove.
    const int s = static_cast<int>(shortSide * (0.25f + 0.1f * k));
    const int half = s / (2 * kCell);
    for (int cy = s / 2; cy + s / 2 <= image.height; cy += kStride) {
      for (int cx = s / 2; cx + s / 2 <= image.width; cx += kStride) {
        const int x0 = std::max(0, cx / kCell - half), x1 = std::min(cw, cx / kCell + half);
        const int y0 = std::max(0, cy / kCell - half), y1 = std::min(ch, cy / kCell + half);
        const std::int32_t *a = cell(x0, y0), *b = cell(x1, y0), *c = cell(x0, y1), *d = cell(x1, y1);
        const std::int32_t n = d[kBins] - b[kBins] - c[kBins] + a[kBins];
        if (3 * n < (x1 - x0) * (y1 - y0)) continue;
        float u = 0;
        for (int i = 0; i < kBins; ++i) u += std::min(static_cast<float>(d[i] - b[i] - c[i] + a[i]) / n, 0.1f);
        samples.push_back({static_cast<float>(cx), static_cast<float>(cy), static_cast<float>(s), u});
        uMax = std::max(uMax, u);
      }
    }
  }
  if (samples.empty() || uMax <= 0) return Result<LocatedGlove>::error("locate: the image is too dark to locate the glove");
  const float sigma = 0.05f * uMax;
  double sw = 0, sx = 0, sy = 0, ss = 0;
  for (const Sample& m : samples) {
    const double w = std::exp(-std::pow((m.u - uMax) / sigma, 2.0f));
    sw += w;
    sx += w * m.x;
    sy += w * m.y;
    ss += w * m.s;
  }
  const double x = sx / sw, y = sy / sw, s = ss / sw;
  LocatedGlove out;
  out.uniformity = uMax;
  const auto square = [&](double side) {
    return ImageRegion{static_cast<int>(x - side / 2), static_cast<int>(y - side / 2), static_cast<int>(x + side / 2),
                       static_cast<int>(y + side / 2)}
        .clippedTo(image.width, image.height);
  };
  out.window = square(s);
  out.box = square(kBoxGrowth * s);
  return out;
}

}  // namespace chromocap::calib
