// §4.1.4, Eq. 4.1: q_p(r) = sum_i q_i exp(-d(r_i, r)^2 / sigma^2) / sum_i exp(-d(r_i, r)^2 / sigma^2),
// sigma the average distance to the neighbours.
#include "chromocap/lookup.h"
#include "chromocap/pose_math.h"

#include <algorithm>
#include <cmath>

namespace chromocap {

void blendWeights(std::span<const Neighbour> neighbours, std::span<float> weights) {
  const std::size_t n = std::min({neighbours.size(), weights.size(), kMaxNeighbours});
  if (n == 0) return;
  double sigma = 0.0;
  for (std::size_t i = 0; i < n; ++i) sigma += neighbours[i].distance;
  sigma /= static_cast<double>(n);
  if (sigma == 0.0) {  // all exact matches
    std::fill_n(weights.begin(), n, 1.f / static_cast<float>(n));
    return;
  }
  // d_i / sigma <= n, so exp(-(d/sigma)^2) can underflow to 0 for far neighbours, but the
  // nearest has d <= sigma and keeps the sum >= exp(-1).
  std::array<double, kMaxNeighbours> raw{};
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = neighbours[i].distance / sigma;
    raw[i] = std::exp(-r * r);
    sum += raw[i];
  }
  for (std::size_t i = 0; i < n; ++i) weights[i] = static_cast<float>(raw[i] / sum);
}

BlendedEstimate blendNeighbours(const DatabaseView& database, std::span<const Neighbour> neighbours) {
  const std::size_t n = std::min(neighbours.size(), kMaxNeighbours);
  std::array<float, kMaxNeighbours> weights{};
  blendWeights(neighbours.first(n), std::span<float>(weights).first(n));
  return blendNeighbours(database, neighbours.first(n), std::span<const float>(weights).first(n));
}

BlendedEstimate blendNeighbours(const DatabaseView& database, std::span<const Neighbour> neighbours,
                                std::span<const float> weights) {
  BlendedEstimate estimate;
  const std::size_t n = std::min({neighbours.size(), weights.size(), kMaxNeighbours});
  float total = 0.f;
  for (std::size_t i = 0; i < n; ++i) total += weights[i];
  if (n == 0 || !(total > 0.f)) return estimate;  // blendPoses needs a positive sum
  std::array<HandPose, kMaxNeighbours> poses;
  Vec2f wrist = Vec2f::Zero();
  float crop = 0.f, depth = 0.f;
  for (std::size_t i = 0; i < n; ++i) {
    poses[i] = database.pose(neighbours[i].index);
    const EntryGeometry g = database.geometry(neighbours[i].index);
    wrist += weights[i] * g.wristTiny;
    crop += weights[i] * g.cropHalfSize;
    depth += weights[i] * g.wristDepthOffsetMm;
  }
  estimate.pose = blendPoses(std::span<const HandPose>(poses).first(n), weights.first(n));
  estimate.geometry = EntryGeometry{wrist, crop, depth};
  return estimate;
}

}  // namespace chromocap
