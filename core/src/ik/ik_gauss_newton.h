// §4.3 / §4.3.1: the one Gauss-Newton loop of IkSolver (one camera) and StereoIkSolver (two,
// §8.2.1). They differ only in where the point constraints come from; the loop, the pose terms
// (prior Q, temporal P), the joint-limit clamp, the step halving and the result are here once
// (ik_solver.h states the update and its choices).
//
// A constraint set `Views` supplies, at the pose of its last setPose():
//   void setPose(const HandPose& q);
//   void addCosts(Energy& e) const;                      // sum w ||r||^2_R, sum ||r||^2, count
//   void addNormals(Normal& h, PoseTangent& g) const;    // J^T W J and J^T W r
// and one view's sums are addConstraintCosts / addConstraintNormals below. Allocation-free.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/ik_constraint.h"
#include "chromocap/ik_covariances.h"
#include "chromocap/ik_solver.h"
#include "chromocap/rasterizer.h"
#include "ik/ik_pose_term.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <optional>
#include <span>

namespace chromocap::ik {

struct Energy {
  double cost = 0.0;
  double squaredPx = 0.0;  // sum of squared reprojection errors, unweighted
  int used = 0;            // constraints in front of their camera
};

// True if a constraint names a vertex outside 0..vertexCount-1.
inline bool hasBadVertex(std::span<const IkConstraint> constraints, int vertexCount) {
  for (const IkConstraint& c : constraints)
    if (c.vertex < 0 || c.vertex >= vertexCount) return true;
  return false;
}

// A constraint with a normal counts only the residual along it: r -> n n^T r, J -> n n^T J.
inline bool alongNormal(const IkConstraint& c, Vec2d& n) {
  if (c.normal.x() == 0.0f && c.normal.y() == 0.0f) return false;
  n = c.normal.cast<double>();
  return true;
}

// One camera's constraints. `point(vertex)` is the posed vertex in that camera's frame (mm);
// a vertex behind the near plane has no projection and adds nothing.
template <class PointFn>
void addConstraintCosts(std::span<const IkConstraint> constraints, const CameraIntrinsics& camera,
                        const Eigen::Matrix2d& information, PointFn point, Energy& e) {
  for (const IkConstraint& c : constraints) {
    const Vec3d p = point(c.vertex);
    if (p.z() < kNearPlaneMm) continue;
    Vec2d r = c.target().cast<double>() - camera.project(p);
    if (Vec2d n; alongNormal(c, n)) r = n * n.dot(r);
    e.cost += c.weight * r.dot(information * r);
    e.squaredPx += r.squaredNorm();
    ++e.used;
  }
}

// The non-zero columns of one constraint's pixel Jacobian: J(:, dofs.index[k]) = columns.col(k),
// every other column zero (IkKinematics::vertexDofs).
struct SparsePixelJacobian {
  VertexDofs dofs;
  Eigen::Matrix<double, 2, kMaxVertexDofs> columns;
};

// d(pixel)/d(camera point) times the vertex Jacobian, on `dofs`' columns only. Each entry sums
// in Eigen's order for the dense product, d(r,0) j(0,c) + d(r,1) j(1,c) + d(r,2) j(2,c).
inline SparsePixelJacobian sparsePixelJacobian(const Eigen::Matrix<double, 2, 3>& d,
                                               const VertexJacobian& j, const VertexDofs& dofs) {
  SparsePixelJacobian s;
  s.dofs = dofs;
  for (int k = 0; k < dofs.count; ++k) {
    const int c = dofs.index[static_cast<std::size_t>(k)];
    for (int r = 0; r < 2; ++r) s.columns(r, k) = d(r, 0) * j(0, c) + d(r, 1) * j(1, c) + d(r, 2) * j(2, c);
  }
  return s;
}

// A dense pixel Jacobian's `dofs` columns (zero elsewhere).
inline SparsePixelJacobian gatherColumns(const PixelJacobian& j, const VertexDofs& dofs) {
  SparsePixelJacobian s;
  s.dofs = dofs;
  for (int k = 0; k < dofs.count; ++k) s.columns.col(k) = j.col(dofs.index[static_cast<std::size_t>(k)]);
  return s;
}

// The same constraints' J^T W J and J^T W r, W = w R^-1; `jacobian(vertex, p)` is
// d(pixel)/d(tangent) at p = point(vertex), as a SparsePixelJacobian. Only the rows and columns
// of its dofs are touched: the dense sums would add exact zeros everywhere else, so h and g are
// bit for bit those of the dense 26 x 26 products (every entry below is a sum of two products,
// in which order does not matter), at a tenth of the work.
template <class PointFn, class JacobianFn>
void addConstraintNormals(std::span<const IkConstraint> constraints, const CameraIntrinsics& camera,
                          const Eigen::Matrix2d& information, PointFn point, JacobianFn jacobian,
                          Normal& h, PoseTangent& g) {
  for (const IkConstraint& c : constraints) {
    const Vec3d p = point(c.vertex);
    if (p.z() < kNearPlaneMm) continue;
    SparsePixelJacobian s = jacobian(c.vertex, p);
    const int m = s.dofs.count;
    Vec2d r = c.target().cast<double>() - camera.project(p);
    if (Vec2d n; alongNormal(c, n)) {  // r -> n n^T r, J -> n n^T J
      r = n * n.dot(r);
      for (int k = 0; k < m; ++k) {
        const double t = n.x() * s.columns(0, k) + n.y() * s.columns(1, k);
        s.columns(0, k) = n.x() * t;
        s.columns(1, k) = n.y() * t;
      }
    }
    const Eigen::Matrix2d w = static_cast<double>(c.weight) * information;
    for (int a = 0; a < m; ++a) {
      const double jw0 = s.columns(0, a) * w(0, 0) + s.columns(1, a) * w(1, 0);  // (J^T W)(a, :)
      const double jw1 = s.columns(0, a) * w(0, 1) + s.columns(1, a) * w(1, 1);
      const int i = s.dofs.index[static_cast<std::size_t>(a)];
      for (int b = 0; b < m; ++b)
        h(i, s.dofs.index[static_cast<std::size_t>(b)]) += jw0 * s.columns(0, b) + jw1 * s.columns(1, b);
      g(i) += jw0 * r.x() + jw1 * r.y();
    }
  }
}

// The pose terms of one solve: q_p, q_h (none: dropped) and their information.
struct PoseTerms {
  const HandPose& prior;
  const std::optional<HandPose>& previous;
  const IkInformation& information;
  // The prior's information for this problem when it differs from the solver's own Q^-1
  // (IkProblem::priorInformation: the k neighbours' spread widens it, ik_prior_spread.h).
  const PoseCovariance* priorOverride = nullptr;
  const PoseCovariance& priorInformation() const { return priorOverride ? *priorOverride : information.prior; }
};

template <class Views>
Energy energy(const HandPose& q, const PoseTerms& terms, Views& views) {
  views.setPose(q);
  Energy e;
  views.addCosts(e);
  e.cost += poseTermCost(q, terms.prior, terms.priorInformation());
  if (terms.previous) e.cost += poseTermCost(q, *terms.previous, terms.information.temporal);
  return e;
}

// The Gauss-Newton step at q; false if the normal equations are not positive definite.
template <class Views>
bool step(const HandPose& q, const PoseTerms& terms, Views& views, PoseTangent& delta) {
  views.setPose(q);
  Normal h = Normal::Zero();
  PoseTangent g = PoseTangent::Zero();
  views.addNormals(h, g);
  addPoseTerm(q, terms.prior, terms.priorInformation(), h, g);
  if (terms.previous) addPoseTerm(q, *terms.previous, terms.information.temporal, h, g);
  const Eigen::LLT<Normal> llt(h);
  if (llt.info() != Eigen::Success) return false;
  delta = llt.solve(g);
  return delta.allFinite();
}

// Fixed iterations from `start` (clamped to the limits); a step that raises the energy is
// halved up to config.maxStepHalvings times, and the loop stops when none lowers it.
template <class Views>
IkResult gaussNewton(const HandModel& model, const IkSolverConfig& config, const HandPose& start,
                     const PoseTerms& terms, Views& views) {
  IkResult out;
  HandPose q = model.clampToLimits(start);
  Energy current = energy(q, terms, views);
  out.initialCost = current.cost;
  out.initialRmsPx = current.used > 0 ? std::sqrt(current.squaredPx / current.used) : 0.0;
  for (int it = 0; it < config.iterations; ++it) {
    PoseTangent delta;
    if (!step(q, terms, views, delta)) {
      out.status = IkStatus::kSingular;
      break;
    }
    bool accepted = false;
    for (int half = 0; half <= config.maxStepHalvings && !accepted; ++half) {
      const HandPose candidate = model.clampToLimits(applyTangent(q, delta));
      const Energy e = energy(candidate, terms, views);
      if (e.cost <= current.cost) {
        q = candidate;
        current = e;
        accepted = true;
      }
      delta *= 0.5;
    }
    if (!accepted) break;  // no step lowers the energy: at a minimum to our precision
    ++out.iterations;
  }
  out.pose = q;
  out.constraintsUsed = current.used;
  out.finalCost = current.cost;
  out.finalRmsPx = current.used > 0 ? std::sqrt(current.squaredPx / current.used) : 0.0;
  return out;
}

}  // namespace chromocap::ik
