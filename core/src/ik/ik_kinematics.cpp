// §4.3: the tangent space, pose differences and the vertex Jacobian of the IK solver.
#include "chromocap/ik_kinematics.h"

#include "chromocap/pose_math.h"

#include <cmath>

namespace chromocap {
namespace {

Eigen::Quaterniond rotationOf(const HandPose& q) { return poseRotation(q).cast<double>(); }

Eigen::Quaterniond expMap(const Vec3d& r) {
  const double angle = r.norm();
  if (angle < 1e-12) return Eigen::Quaterniond(1.0, 0.5 * r.x(), 0.5 * r.y(), 0.5 * r.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle));
}

// The rotation vector of angle <= pi (the quaternion is taken with w >= 0).
Vec3d logMap(Eigen::Quaterniond u) {
  u.normalize();
  if (u.w() < 0.0) u.coeffs() = -u.coeffs();
  const Vec3d v = u.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  return v * (2.0 * std::atan2(s, u.w()) / s);
}

Eigen::Matrix3d skew(const Vec3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

HandPose applyTangent(const HandPose& q, const PoseTangent& d) {
  HandPose out = q;
  for (int i = 0; i < kDofCount; ++i) {
    if (i < dof::kRx || i > dof::kRz) out[i] = static_cast<float>(q[i] + d[i]);
  }
  const Eigen::Quaterniond r = expMap(d.segment<3>(dof::kRx)) * rotationOf(q);
  setPoseRotation(out, r.cast<float>());
  return out;
}

PoseTangent poseDifference(const HandPose& a, const HandPose& b) {
  PoseTangent d = (a.cast<double>() - b.cast<double>());
  d.segment<3>(dof::kRx) = logMap(rotationOf(a) * rotationOf(b).conjugate());
  return d;
}

Eigen::Matrix3d rotationDifferenceJacobian(const Vec3d& phi) {
  // log(exp(d) exp(phi)) = phi + J_l^-1(phi) d + O(d^2), with
  // J_l^-1 = I - [phi]x / 2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [phi]x^2, t = |phi|.
  const double t = phi.norm();
  const Eigen::Matrix3d k = skew(phi);
  double c = 1.0 / 12.0;  // the limit at t -> 0
  if (t > 1e-4) {
    const double s = std::sin(t);
    // At t -> pi, (1 + cos t) / sin t -> 0: the coefficient tends to 1 / t^2.
    c = std::abs(s) < 1e-9 ? 1.0 / (t * t) : 1.0 / (t * t) - (1.0 + std::cos(t)) / (2.0 * t * s);
  }
  return Eigen::Matrix3d::Identity() - 0.5 * k + c * k * k;
}

Eigen::Matrix<double, 2, 3> projectionJacobian(const CameraIntrinsics& camera, const Vec3d& p) {
  const double iz = 1.0 / p.z();
  const double x = p.x() * iz, y = p.y() * iz;
  Eigen::Matrix<double, 2, 3> dn;  // d(normalised point) / dp
  dn << iz, 0.0, -x * iz, 0.0, iz, -y * iz;
  // The OpenCV distortion of camera.cpp, differentiated.
  const auto& k = camera.distortion;
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
  const double dRadial = k[0] + r2 * (2.0 * k[1] + 3.0 * r2 * k[4]);  // d radial / d r2
  const double p1 = k[2], p2 = k[3];
  Eigen::Matrix2d dd;
  dd(0, 0) = radial + 2.0 * x * x * dRadial + 2.0 * p1 * y + 6.0 * p2 * x;
  dd(0, 1) = 2.0 * x * y * dRadial + 2.0 * p1 * x + 2.0 * p2 * y;
  dd(1, 0) = 2.0 * x * y * dRadial + 2.0 * p1 * x + 2.0 * p2 * y;
  dd(1, 1) = radial + 2.0 * y * y * dRadial + 6.0 * p1 * y + 2.0 * p2 * x;
  const Eigen::Matrix2d f = Eigen::Vector2d(camera.fx, camera.fy).asDiagonal();
  return f * dd * dn;
}

IkKinematics::IkKinematics(const HandModel& model) : model_(&model) {
  // The same rest transforms as HandModel::create: identity root, every angle zero.
  std::array<Eigen::Isometry3f, kBoneCount> rest;
  model.boneTransforms(HandPose::Zero(), rest);
  for (int b = 0; b < kBoneCount; ++b) {
    restInverse_[static_cast<std::size_t>(b)] = rest[static_cast<std::size_t>(b)].inverse();
  }
  setPose(HandModel::neutralPose());
}

void IkKinematics::setPose(const HandPose& q) {
  model_->boneTransforms(q, bones_);
  for (std::size_t b = 0; b < bones_.size(); ++b) skin_[b] = bones_[b] * restInverse_[b];
}

Vec3d IkKinematics::vertex(int v) const {
  const Mesh& mesh = model_->mesh();
  const auto k = static_cast<std::size_t>(v);
  return (skin_[mesh.vertexBone[k]] * mesh.vertices[k]).cast<double>();
}

VertexDofs IkKinematics::vertexDofs(int v) const {
  const int bone = model_->mesh().vertexBone[static_cast<std::size_t>(v)];
  VertexDofs d;
  for (int k = dof::kTx; k <= dof::kRz; ++k) d.index[static_cast<std::size_t>(d.count++)] = k;
  if (bone == kPalmBone) return d;
  const int finger = (bone - 1) / 3, segment = (bone - 1) % 3;
  for (int k = 0; k <= segment + 1; ++k) d.index[static_cast<std::size_t>(d.count++)] = dof::finger(finger, k);
  return d;
}

VertexJacobian IkKinematics::vertexJacobian(int v) const {
  const int bone = model_->mesh().vertexBone[static_cast<std::size_t>(v)];
  const Vec3d p = vertex(v);
  const Vec3d wrist = bones_[kPalmBone].translation().cast<double>();
  VertexJacobian j = VertexJacobian::Zero();
  j.block<3, 3>(0, dof::kTx).setIdentity();
  j.block<3, 3>(0, dof::kRx) = -skew(p - wrist);  // d/dd of exp([d]x)(p - t) + t
  if (bone == kPalmBone) return j;
  const int finger = (bone - 1) / 3, segment = (bone - 1) % 3;
  auto revolute = [&](int dofIndex, const Vec3d& axis, const Vec3d& origin) {
    j.col(dofIndex) = axis.cross(p - origin);
  };
  // Base joint (hand_model.h): root * restFrame * R_z(sign * abduction) * R_-x(flexion).
  const Eigen::Isometry3f& base = bones_[static_cast<std::size_t>(fingerBone(finger, 0))];
  const Vec3d baseOrigin = base.translation().cast<double>();
  const Mat3f palmFrame = bones_[kPalmBone].linear() * model_->finger(finger).restFrame;
  revolute(dof::finger(finger, 1),
           (model_->finger(finger).abductionSign * palmFrame.col(2)).cast<double>(), baseOrigin);
  revolute(dof::finger(finger, 0), -base.linear().col(0).cast<double>(), baseOrigin);
  for (int s = 1; s <= segment; ++s) {  // middle (PIP) and distal (DIP) flexion
    const Eigen::Isometry3f& b = bones_[static_cast<std::size_t>(fingerBone(finger, s))];
    revolute(dof::finger(finger, s + 1), -b.linear().col(0).cast<double>(),
             b.translation().cast<double>());
  }
  return j;
}

}  // namespace chromocap
