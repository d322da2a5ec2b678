#include "peak_alignment.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace chromocap::calib {

Vec2f applyAffine(const Affine2x3& a, const Vec2f& q) { return a.leftCols<2>() * q + a.col(2); }

namespace {

float score(const Affine2x3& a, std::span<const Vec2f> image, std::span<const Vec2f> model, float r2, float bound) {
  float cost = 0;
  for (const Vec2f& p : model) {
    float best = r2;
    for (const Vec2f& q : image) best = std::min(best, (applyAffine(a, q) - p).squaredNorm());
    cost += best;
    if (cost >= bound) return cost;
  }
  return cost;
}

}  // namespace

Result<PeakAlignment> alignPeaks(std::span<const Vec2f> image, std::span<const Vec2f> model,
                                 const AlignmentOptions& options) {
  if (image.size() < 3 || model.size() < 3) {
    return Result<PeakAlignment>::error("colour alignment: needs 3 or more chrominance peaks, found " +
                                        std::to_string(image.size()) + " in the image");
  }
  const float r2 = options.inlierRadius * options.inlierRadius;
  PeakAlignment best;
  best.cost = std::numeric_limits<float>::max();
  const std::size_t n = image.size(), m = model.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Eigen::Matrix3f q;
        q << image[i].x(), image[j].x(), image[k].x(), image[i].y(), image[j].y(), image[k].y(), 1, 1, 1;
        const float det = q.determinant();
        if (std::abs(det) < 1e-6f) continue;  // collinear peaks fix no affine map
        const Eigen::Matrix3f qInv = q.inverse();
        for (std::size_t a = 0; a < m; ++a) {
          for (std::size_t b = 0; b < m; ++b) {
            if (b == a) continue;
            for (std::size_t c = 0; c < m; ++c) {
              if (c == a || c == b) continue;
              Eigen::Matrix<float, 2, 3> p;
              p << model[a].x(), model[b].x(), model[c].x(), model[a].y(), model[b].y(), model[c].y();
              const Affine2x3 affine = p * qInv;
              // Signed: a white balance (positive channel gains) never mirrors the chrominance plane,
              // and the hue ring of a glove fits its mirror image almost as well.
              const float area = affine.leftCols<2>().determinant();
              if (!(area * options.maxAreaChange >= 1.0f && area <= options.maxAreaChange)) continue;
              const float cost = score(affine, image, model, r2, best.cost);
              if (cost < best.cost) {
                best.cost = cost;
                best.affine = affine;
              }
            }
          }
        }
      }
    }
  }
  if (best.cost == std::numeric_limits<float>::max()) {
    return Result<PeakAlignment>::error("colour alignment: no admissible affine map (peaks collinear)");
  }
  // Each model colour takes its nearest mapped image peak within r; an image peak serves one colour
  // (the nearer one when two compete).
  best.peakOfColour.assign(m, -1);
  std::vector<float> claimed(n, std::numeric_limits<float>::max());
  std::vector<int> owner(n, -1);
  for (std::size_t k = 0; k < m; ++k) {
    float bestD = r2;
    int bestI = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const float d = (applyAffine(best.affine, image[i]) - model[k]).squaredNorm();
      if (d < bestD) {
        bestD = d;
        bestI = static_cast<int>(i);
      }
    }
    if (bestI < 0) continue;
    const auto bi = static_cast<std::size_t>(bestI);
    if (bestD < claimed[bi]) {
      if (owner[bi] >= 0) best.peakOfColour[static_cast<std::size_t>(owner[bi])] = -1;
      claimed[bi] = bestD;
      owner[bi] = static_cast<int>(k);
      best.peakOfColour[k] = bestI;
    }
  }
  best.matched = static_cast<int>(std::count_if(best.peakOfColour.begin(), best.peakOfColour.end(), [](int v) { return v >= 0; }));
  return best;
}

}  // namespace chromocap::calib
