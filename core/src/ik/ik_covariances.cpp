// §4.3 / §5.3.4: the covariances R, Q, P: validation, defaults, learning and the local-average
// reference.
#include "chromocap/ik_covariances.h"

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/ik_kinematics.h"
#include "chromocap/pose_math.h"
#include "chromocap/rasterizer.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace chromocap {
namespace {

template <int N>
Status validateMatrix(const Eigen::Matrix<double, N, N>& m, const char* name) {
  const std::string field = std::string("field '") + name + "'";
  if (!m.allFinite()) return Status::error(field + ": an entry is not finite");
  const double scale = m.cwiseAbs().maxCoeff();
  for (int r = 0; r < N; ++r) {
    for (int c = r + 1; c < N; ++c) {
      if (std::abs(m(r, c) - m(c, r)) > 1e-9 * scale) {
        return Status::error(field + ": not symmetric at (" + std::to_string(r) +
                             ", " + std::to_string(c) + ")");
      }
    }
  }
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(m);
  if (llt.info() != Eigen::Success || !(m.diagonal().minCoeff() > 0.0))
    return Status::error(field + ": not positive definite");
  return Status::ok();
}

PoseCovariance diagonal(double xy, double z, double rotation, double finger) {
  PoseTangent d = PoseTangent::Constant(finger);
  d[dof::kTx] = d[dof::kTy] = xy;
  d[dof::kTz] = z;
  d.segment<3>(dof::kRx).setConstant(rotation);
  return d.cwiseAbs2().asDiagonal();
}

// Shrinks toward the diagonal, then lifts each diagonal entry to its floor (adding to the
// diagonal keeps a positive semi-definite matrix positive definite).
PoseCovariance regularise(const PoseCovariance& sample, const IkLearningOptions& o) {
  PoseCovariance s = (1.0 - o.shrinkage) * sample;
  s.diagonal() = sample.diagonal();
  for (int i = 0; i < kDofCount; ++i) {
    const double floor = i < dof::kRx ? o.translationFloorMm2
                         : i < dof::kFirstFinger ? o.rotationFloorRad2
                                                 : o.fingerFloorRad2;
    s(i, i) = std::max(s(i, i), floor);
  }
  return s;
}

}  // namespace

Status validateIkCovariances(const IkCovariances& c) {
  if (Status s = validateMatrix<2>(c.constraint, "constraint"); !s) return s;
  if (Status s = validateMatrix<kDofCount>(c.prior, "prior"); !s) return s;
  return validateMatrix<kDofCount>(c.temporal, "temporal");
}

IkInformation ikInformation(const IkCovariances& c) {
  IkInformation info;
  info.constraint = c.constraint.inverse();
  info.prior = c.prior.llt().solve(PoseCovariance::Identity());
  info.temporal = c.temporal.llt().solve(PoseCovariance::Identity());
  info.prior = 0.5 * (info.prior + info.prior.transpose()).eval();
  info.temporal = 0.5 * (info.temporal + info.temporal.transpose()).eval();
  return info;
}

IkCovariances defaultIkCovariances() {
  IkCovariances c;
  c.constraint = 9.0 * Eigen::Matrix2d::Identity();
  c.prior = diagonal(15.0, 40.0, 0.15, 0.25);
  c.temporal = diagonal(10.0, 10.0, 0.1, 0.15);
  return c;
}

Result<IkCovariances> learnIkCovariances(std::span<const IkTrainingFrame> frames,
                                         const HandModel& model, const CameraIntrinsics& camera,
                                         const IkLearningOptions& options) {
  if (!(options.shrinkage >= 0.0 && options.shrinkage <= 1.0))
    return Status::error("ik learning: shrinkage must be in [0, 1]");
  if (!(options.constraintFloorPx2 > 0.0 && options.translationFloorMm2 > 0.0 &&
        options.rotationFloorRad2 > 0.0 && options.fingerFloorRad2 > 0.0))
    return Status::error("ik learning: every variance floor must be positive");
  IkKinematics kinematics(model);
  Eigen::Matrix2d r = Eigen::Matrix2d::Zero();
  PoseCovariance q = PoseCovariance::Zero(), p = PoseCovariance::Zero();
  long constraints = 0, temporalFrames = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const IkTrainingFrame& frame = frames[f];
    kinematics.setPose(frame.reference);
    for (const IkConstraint& c : frame.constraints) {
      if (c.vertex < 0 || c.vertex >= kinematics.vertexCount())
        return Status::error("ik learning: frame " + std::to_string(f) + ": vertex " +
                             std::to_string(c.vertex) + " is outside the mesh");
      const Vec3d v = kinematics.vertex(c.vertex);
      if (v.z() < kNearPlaneMm) continue;
      const Vec2d e = c.target().cast<double>() - camera.project(v);
      r += static_cast<double>(c.weight) * e * e.transpose();
      ++constraints;
    }
    const PoseTangent ep = poseDifference(frame.prior, frame.reference);
    q += ep * ep.transpose();
    if (frame.previous) {
      const PoseTangent eh = poseDifference(*frame.previous, frame.reference);
      p += eh * eh.transpose();
      ++temporalFrames;
    }
  }
  const auto need = static_cast<long>(options.minFrames);
  if (static_cast<long>(frames.size()) < need)
    return Status::error("ik learning: prior: " + std::to_string(frames.size()) +
                         " frames, need at least " + std::to_string(need));
  if (temporalFrames < need)
    return Status::error("ik learning: temporal: " + std::to_string(temporalFrames) +
                         " frames with a previous pose, need at least " + std::to_string(need));
  if (constraints < need)
    return Status::error("ik learning: constraint: " + std::to_string(constraints) +
                         " constraints, need at least " + std::to_string(need));
  IkCovariances out;
  out.constraint = r / static_cast<double>(constraints);
  for (int i = 0; i < 2; ++i)
    out.constraint(i, i) = std::max(out.constraint(i, i), options.constraintFloorPx2);
  out.prior = regularise(q / static_cast<double>(frames.size()), options);
  out.temporal = regularise(p / static_cast<double>(temporalFrames), options);
  if (Status s = validateIkCovariances(out); !s) return Status::error("ik learning: " + s.message());
  return out;
}

void ikReferencePoses(std::span<const HandPose> estimates, std::span<HandPose> out) {
  const auto n = static_cast<std::ptrdiff_t>(std::min(estimates.size(), out.size()));
  constexpr std::ptrdiff_t kHalfWindow = 2;  // S = {-2, ..., 2}
  const std::array<float, 2 * kHalfWindow + 1> weights{1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, i - kHalfWindow);
    const std::ptrdiff_t hi = std::min<std::ptrdiff_t>(n - 1, i + kHalfWindow);
    const auto count = static_cast<std::size_t>(hi - lo + 1);
    out[static_cast<std::size_t>(i)] =
        blendPoses(estimates.subspan(static_cast<std::size_t>(lo), count),
                   std::span<const float>(weights.data(), count));
  }
}

}  // namespace chromocap
