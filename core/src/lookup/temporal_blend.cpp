// §4.3.1 before Eq. 4.1: the neighbours' weights times their likelihood under q_h
// (temporal_blend.h says why and how).
#include "chromocap/temporal_blend.h"

#include "chromocap/ik_kinematics.h"
#include "chromocap/lookup.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace chromocap {

TemporalBlendInformation temporalBlendInformation(const IkCovariances& covariances) {
  const PoseCovariance sum = covariances.prior + covariances.temporal;
  const TemporalBlendInformation block =
      sum.bottomRightCorner<kTemporalBlendDofs, kTemporalBlendDofs>();
  return block.llt().solve(TemporalBlendInformation::Identity());
}

void reweightByPrevious(std::span<const HandPose> placed, const HandPose& previous,
                        const TemporalBlendInformation& information, double gain,
                        std::span<float> weights) {
  const std::size_t n = std::min({placed.size(), weights.size(), kMaxNeighbours});
  std::array<double, kMaxNeighbours> logWeight{};
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    logWeight[i] = weights[i] > 0.0f ? std::log(static_cast<double>(weights[i]))
                                     : -std::numeric_limits<double>::infinity();
    if (gain > 0.0 && weights[i] > 0.0f) {
      const Eigen::Matrix<double, kTemporalBlendDofs, 1> e =
          poseDifference(placed[i], previous).tail<kTemporalBlendDofs>();
      logWeight[i] -= 0.5 * gain * e.dot(information * e);
    }
    best = std::max(best, logWeight[i]);
  }
  if (!std::isfinite(best)) return;  // every weight 0
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += logWeight[i] = std::exp(logWeight[i] - best);
  for (std::size_t i = 0; i < n; ++i) weights[i] = static_cast<float>(logWeight[i] / sum);
}

}  // namespace chromocap
