#include "flat_hand_ik.h"

#include "chromocap/ik_solver.h"
#include "chromocap/pose_math.h"

#include <Eigen/Geometry>

#include <cmath>

namespace chromocap::calib {
namespace {

constexpr double kDegree = M_PI / 180.0;

IkCovariances flatPrior(const Eigen::Matrix2d& constraint, const DeskPlane& desk) {
  IkCovariances c;
  c.constraint = constraint;
  c.prior = PoseCovariance::Zero();
  c.prior.topLeftCorner<3, 3>() = 1e6 * Mat3d::Identity();  // (1 m)^2: depth is what is measured
  // Rotation perturbations are in the camera frame (ik_kinematics.h): loose about the desk normal.
  const Vec3d n = desk.normal();
  const double tilt = std::pow(1.0 * kDegree, 2), yaw = std::pow(30.0 * kDegree, 2);
  c.prior.block<3, 3>(3, 3) = tilt * Mat3d::Identity() + (yaw - tilt) * n * n.transpose();
  for (int i = 6; i < kDofCount; ++i) c.prior(i, i) = std::pow(3.0 * kDegree, 2);
  c.temporal = PoseCovariance::Identity();  // unused: no previous pose
  return c;
}

}  // namespace

HandPose flattenOntoDesk(const HandPose& tracked, const DeskPlane& desk) {
  const Mat3d r = poseRotation(tracked).toRotationMatrix().cast<double>();
  const Vec3d z = desk.normal();
  Vec3d y = r.col(1) - r.col(1).dot(z) * z;  // the fingers' direction in the desk plane
  if (y.norm() < 1e-6) y = desk.rotation.col(1);  // fingers straight along the normal: any yaw
  y.normalize();
  Mat3d flat;
  flat.col(0) = y.cross(z);
  flat.col(1) = y;
  flat.col(2) = z;
  HandPose q = HandPose::Zero();
  q.head<3>() = tracked.head<3>();
  setPoseRotation(q, Eigen::Quaternionf(flat.cast<float>()));
  return q;
}

std::optional<HandPose> solveFlatOnDesk(const HandModel& model, const CameraIntrinsics& camera,
                                        const Eigen::Matrix2d& constraintCovariance,
                                        const IkConstraintSet& constraints, const HandPose& tracked,
                                        const DeskPlane& desk) {
  if (constraints.count < 4) return std::nullopt;
  // §4.3's plain correspondences: each vertex onto its patch's observed centroid. The tracker's
  // offsets were measured in its own predicted view, whose tilt this solve replaces.
  IkConstraintSet plain = constraints;
  for (int i = 0; i < plain.count; ++i) plain.items[static_cast<std::size_t>(i)].offset = Vec2f::Zero();
  IkSolverConfig config;
  config.iterations = 20;
  Result<IkSolver> solver = IkSolver::create(model, camera, flatPrior(constraintCovariance, desk), config);
  if (!solver) return std::nullopt;  // the covariances above are valid by construction
  IkProblem problem;
  problem.prior = flattenOntoDesk(tracked, desk);
  problem.constraints = plain.view();
  const IkResult result = solver->solve(problem);
  if (result.status != IkStatus::kOk) return std::nullopt;
  return result.pose;
}

}  // namespace chromocap::calib
