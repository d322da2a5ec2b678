// The kinematic pieces of the §4.3 Gauss-Newton solver: the tangent space it steps in, pose
// differences in that space, and the analytic Jacobian of a projected mesh vertex.
//
// Tangent space (26 numbers, the order of HandPose): d[0..2] a translation of the wrist (mm);
// d[3..5] a rotation perturbation in the camera frame, R = exp([d]x) R0 around the current
// rotation R0 (so a step never differences rotation vectors: the neutral pose sits at a
// rotation of pi about z, where the rotation vector wraps); d[6..25] finger angles (rad).
#pragma once

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/types.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace chromocap {

using PoseTangent = Eigen::Matrix<double, kDofCount, 1>;
using VertexJacobian = Eigen::Matrix<double, 3, kDofCount>;  // d(camera point) / d(tangent)
using PixelJacobian = Eigen::Matrix<double, 2, kDofCount>;   // d(pixel) / d(tangent)

// At most this many tangent coordinates move one vertex: the root's six and one finger's four.
inline constexpr int kMaxVertexDofs = 10;
// The tangent coordinates a vertex's Jacobian can be non-zero in, ascending (index[0..count)).
struct VertexDofs {
  int count = 0;
  std::array<int, kMaxVertexDofs> index{};
};

// q (+) d: translation and finger angles add, the rotation becomes exp([d_r]x) R(q). No clamp.
HandPose applyTangent(const HandPose& q, const PoseTangent& d);
// a (-) b: the tangent d with b (+) d = a; the rotation part is log(R(a) R(b)^T), of angle <= pi.
PoseTangent poseDifference(const HandPose& a, const HandPose& b);
// The derivative of poseDifference(b (+) d, ref) with respect to d at d = 0: identity except
// the rotation block, which is the inverse left Jacobian of SO(3) at log(R(b) R(ref)^T).
Eigen::Matrix3d rotationDifferenceJacobian(const Vec3d& logRotation);

// d(pixel)/d(camera point) of CameraIntrinsics::project at p (z > 0), distortion included:
// the OpenCV model (k1, k2, p1, p2, k3) is differentiated exactly, not neglected.
Eigen::Matrix<double, 2, 3> projectionJacobian(const CameraIntrinsics& camera, const Vec3d& p);

// Forward kinematics of single vertices for the solver: poses only the vertices asked for
// (the solver needs at most twenty per iteration, not the whole mesh). Holds a pointer to the
// model, which must outlive it.
class IkKinematics {
 public:
  explicit IkKinematics(const HandModel& model);

  const HandModel& model() const { return *model_; }
  int vertexCount() const { return static_cast<int>(model_->mesh().vertices.size()); }

  // Bone transforms for q. Allocation-free.
  void setPose(const HandPose& q);
  // Camera-frame position of mesh vertex v at the current pose (as HandModel::pose).
  Vec3d vertex(int v) const;
  // d(vertex)/d(tangent): translation I; rotation -[p - t]x; each revolute finger joint that
  // carries the vertex's bone a x (p - o) with a its unit axis and o its origin (camera frame).
  VertexJacobian vertexJacobian(int v) const;
  // The columns of vertexJacobian(v) that can be non-zero: the root's six, and for a finger
  // vertex its finger's abduction and base flexion and the flexions between the base and its
  // bone. Every other column is exactly zero, so the solver's J^T W J sums over these alone.
  VertexDofs vertexDofs(int v) const;

 private:
  const HandModel* model_;
  std::array<Eigen::Isometry3f, kBoneCount> restInverse_{};  // hand frame -> bone frame at rest
  std::array<Eigen::Isometry3f, kBoneCount> bones_{};        // bone frame -> camera frame
  std::array<Eigen::Isometry3f, kBoneCount> skin_{};         // bones_ * restInverse_
};

}  // namespace chromocap
