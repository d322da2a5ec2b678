// The analytic Jacobians of ik_kinematics.h against central finite differences, and the
// tangent-space operations.
#include "chromocap/ik_kinematics.h"

#include "ik_test_scene.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace chromocap {
namespace {

using iktest::kDeg;

// Central difference of the posed vertex (HandModel::pose, the model's own path) along
// tangent direction k.
Vec3d numericColumn(const HandModel& m, const HandPose& q, int v, int k, double eps) {
  PosedMesh plus, minus;
  PoseTangent d = PoseTangent::Zero();
  d[k] = eps;
  m.pose(applyTangent(q, d), plus);
  m.pose(applyTangent(q, -d), minus);
  const auto i = static_cast<std::size_t>(v);
  return (plus.vertices[i].cast<double>() - minus.vertices[i].cast<double>()) / (2.0 * eps);
}

Vec2d numericPixelColumn(const HandModel& m, const CameraIntrinsics& cam, const HandPose& q,
                         int v, int k, double eps) {
  PosedMesh plus, minus;
  PoseTangent d = PoseTangent::Zero();
  d[k] = eps;
  m.pose(applyTangent(q, d), plus);
  m.pose(applyTangent(q, -d), minus);
  const auto i = static_cast<std::size_t>(v);
  return (cam.project(plus.vertices[i].cast<double>()) -
          cam.project(minus.vertices[i].cast<double>())) / (2.0 * eps);
}

// Step sizes: 0.05 mm in translation, 1e-3 rad in angle (the pose is float).
double stepFor(int k) { return k < dof::kRx ? 0.05 : 1e-3; }

TEST(IkKinematics, VertexPositionsMatchTheModelsPose) {
  const HandModel m = HandModel::create();
  IkKinematics k(m);
  std::mt19937 rng(7);
  PosedMesh posed;
  for (int trial = 0; trial < 5; ++trial) {
    const HandPose q = iktest::randomPose(m, rng);
    m.pose(q, posed);
    k.setPose(q);
    for (int v = 0; v < k.vertexCount(); v += 7)
      EXPECT_LT((k.vertex(v) - posed.vertices[static_cast<std::size_t>(v)].cast<double>()).norm(), 1e-3);
  }
}

TEST(IkKinematics, VertexJacobianMatchesCentralDifferencesOnEveryBone) {
  const HandModel m = HandModel::create();
  IkKinematics k(m);
  std::mt19937 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const std::vector<int> vertices = iktest::randomVerticesOnEveryBone(m, 3, rng);
    const HandPose q = iktest::randomPose(m, rng);
    k.setPose(q);
    for (const int v : vertices) {
      const VertexJacobian j = k.vertexJacobian(v);
      double scale = 0.0;
      for (int c = 0; c < kDofCount; ++c) scale = std::max(scale, j.col(c).norm());
      for (int c = 0; c < kDofCount; ++c) {
        const Vec3d numeric = numericColumn(m, q, v, c, stepFor(c));
        // Relative to the column, with a floor of 0.1% of the largest column for the zeros.
        EXPECT_LE((j.col(c) - numeric).norm(), 1e-2 * numeric.norm() + 1e-3 * scale)
            << "trial " << trial << " vertex " << v << " bone "
            << int(m.mesh().vertexBone[static_cast<std::size_t>(v)]) << " dof " << c << "\n"
            << j.col(c).transpose() << "\n" << numeric.transpose();
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * kBoneCount * 3 * kDofCount);
}

// vertexDofs names every column of the vertex Jacobian that is not exactly zero (the solver
// sums J^T W J over those alone), ascending, and no more than the bone's chain moves.
TEST(IkKinematics, VertexDofsHoldEveryNonZeroColumn) {
  const HandModel m = HandModel::create();
  IkKinematics k(m);
  std::mt19937 rng(19);
  for (int trial = 0; trial < 4; ++trial) {
    k.setPose(iktest::randomPose(m, rng));
    for (int v = 0; v < k.vertexCount(); ++v) {
      const VertexDofs d = k.vertexDofs(v);
      const int bone = m.mesh().vertexBone[static_cast<std::size_t>(v)];
      ASSERT_EQ(d.count, bone == kPalmBone ? 6 : 6 + 2 + (bone - 1) % 3) << "vertex " << v;
      const VertexJacobian j = k.vertexJacobian(v);
      std::array<bool, kDofCount> listed{};
      for (int i = 0; i < d.count; ++i) {
        const int c = d.index[static_cast<std::size_t>(i)];
        if (i > 0) {
          ASSERT_LT(d.index[static_cast<std::size_t>(i - 1)], c);
        }
        listed[static_cast<std::size_t>(c)] = true;
      }
      for (int c = 0; c < kDofCount; ++c) {
        if (!listed[static_cast<std::size_t>(c)]) {
          ASSERT_TRUE((j.col(c).array() == 0.0).all()) << "vertex " << v << " dof " << c;
        }
      }
    }
  }
}

TEST(IkKinematics, PixelJacobianMatchesCentralDifferencesWithAndWithoutDistortion) {
  const HandModel m = HandModel::create();
  IkKinematics k(m);
  std::mt19937 rng(13);
  for (const CameraIntrinsics& cam : {iktest::pinholeCamera(), iktest::distortedCamera()}) {
    for (int trial = 0; trial < 4; ++trial) {
      const std::vector<int> vertices = iktest::randomVerticesOnEveryBone(m, 2, rng);
      const HandPose q = iktest::randomPose(m, rng);
      k.setPose(q);
      for (const int v : vertices) {
        const PixelJacobian j = projectionJacobian(cam, k.vertex(v)) * k.vertexJacobian(v);
        double scale = 0.0;
        for (int c = 0; c < kDofCount; ++c) scale = std::max(scale, j.col(c).norm());
        for (int c = 0; c < kDofCount; ++c) {
          const Vec2d numeric = numericPixelColumn(m, cam, q, v, c, stepFor(c));
          EXPECT_LE((j.col(c) - numeric).norm(), 1e-2 * numeric.norm() + 1e-3 * scale)
              << "distortion k1 " << cam.distortion[0] << " vertex " << v << " dof " << c;
        }
      }
    }
  }
}

TEST(IkKinematics, ProjectionJacobianMatchesDifferencesAwayFromTheAxis) {
  const CameraIntrinsics cam = iktest::distortedCamera();
  for (const Vec3d& p : {Vec3d(180.0, -120.0, 400.0), Vec3d(-5.0, 3.0, 300.0), Vec3d(0.0, 0.0, 500.0)}) {
    const Eigen::Matrix<double, 2, 3> j = projectionJacobian(cam, p);
    for (int c = 0; c < 3; ++c) {
      Vec3d d = Vec3d::Zero();
      d[c] = 1e-4;
      const Vec2d numeric = (cam.project(p + d) - cam.project(p - d)) / 2e-4;
      EXPECT_LT((j.col(c) - numeric).norm(), 1e-6 * (1.0 + numeric.norm()));
    }
  }
}

TEST(IkKinematics, TangentStepsAndDifferencesAreInverseAcrossTheWrap) {
  // Rotations near pi about z, where the rotation vector flips: differences stay small.
  HandPose a = HandModel::neutralPose();
  HandPose b = a;
  setPoseRotation(a, Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float> - 0.02f, Vec3f::UnitZ())));
  setPoseRotation(b, Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float> + 0.03f, Vec3f::UnitZ())));
  const PoseTangent d = poseDifference(b, a);
  EXPECT_NEAR(d.segment<3>(dof::kRx).norm(), 0.05, 1e-5);  // not ~2 pi
  const HandPose back = applyTangent(a, d);
  EXPECT_LT(poseDifference(back, b).norm(), 1e-5);
  b[dof::finger(1, 0)] = 0.4f;
  b[dof::kTz] = 610.0f;
  const PoseTangent e = poseDifference(b, a);
  EXPECT_NEAR(e[dof::finger(1, 0)], 0.4, 1e-6);
  EXPECT_NEAR(e[dof::kTz], 10.0, 1e-4);
}

TEST(IkKinematics, RotationDifferenceJacobianMatchesDifferences) {
  std::mt19937 rng(17);
  for (const float angle : {0.0f, 0.3f, 2.0f, 3.1f}) {
    HandPose q = HandPose::Zero(), ref = HandPose::Zero();
    setPoseRotation(ref, iktest::randomRotation(rng));
    const Vec3f axis = iktest::randomRotation(rng).vec().normalized();
    setPoseRotation(q, Eigen::Quaternionf(Eigen::AngleAxisf(angle, axis)) * poseRotation(ref));
    const PoseTangent e = poseDifference(q, ref);
    const Eigen::Matrix3d j = rotationDifferenceJacobian(e.segment<3>(dof::kRx));
    for (int c = 0; c < 3; ++c) {
      PoseTangent d = PoseTangent::Zero();
      d[dof::kRx + c] = 1e-3;
      const Vec3d numeric = (poseDifference(applyTangent(q, d), ref).segment<3>(dof::kRx) -
                             poseDifference(applyTangent(q, -d), ref).segment<3>(dof::kRx)) / 2e-3;
      EXPECT_LT((j.col(c) - numeric).norm(), 2e-2 * numeric.norm()) << "angle " << angle;
    }
  }
}

}  // namespace
}  // namespace chromocap
