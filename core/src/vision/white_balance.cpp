#include "chromocap/white_balance.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "vision/fixed_point.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace chromocap {

bool solveWhiteBalance(std::span<const Vec3f> observed, std::span<const Vec3f> model,
                       std::span<const float> weights, Mat3f& w) {
  assert(observed.size() == model.size() && observed.size() == weights.size());
  if (observed.size() < 3) return false;
  // Row i of W solves min sum_k w_k (W_i . p'_k - mu_k,i)^2: A W_i^T = b_i with
  // A = sum w_k p'_k p'_k^T and b_i = sum w_k mu_k,i p'_k. In double: colours are 0..255, so
  // A's entries reach ~1e6 per pair.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();  // column i is b_i
  for (std::size_t k = 0; k < observed.size(); ++k) {
    assert(weights[k] >= 0.0f);
    const Eigen::Vector3d p = observed[k].cast<double>();
    a += static_cast<double>(weights[k]) * p * p.transpose();
    b += static_cast<double>(weights[k]) * p * model[k].cast<double>().transpose();
  }
  // Refuse a near-singular system (all observed colours on a plane through black, e.g. three
  // pairs of one hue): its solution would amplify noise without bound.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev(0) > 1e-6 * ev(2)) || !(ev(2) > 0.0)) return false;
  const Eigen::Matrix3d rows = a.ldlt().solve(b);  // column i is W_i^T
  if (!rows.allFinite()) return false;
  w = rows.transpose().cast<float>();
  return true;
}

WhiteBalanceQ12 WhiteBalanceQ12::fromMatrix(const Mat3f& w) {
  WhiteBalanceQ12 q;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const float v = std::isfinite(w(i, j)) ? std::clamp(w(i, j), -kMaxWhiteBalanceGain, kMaxWhiteBalanceGain) : 0.0f;
      q.m[static_cast<std::size_t>(3 * i + j)] =
          static_cast<std::int32_t>(vision::toFixed(v, kWhiteBalanceFractionBits));
    }
  }
  return q;
}

Mat3f WhiteBalanceQ12::toMatrix() const {
  Mat3f w;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      w(i, j) = static_cast<float>(m[static_cast<std::size_t>(3 * i + j)]) /
                static_cast<float>(1 << kWhiteBalanceFractionBits);
    }
  }
  return w;
}

}  // namespace chromocap
