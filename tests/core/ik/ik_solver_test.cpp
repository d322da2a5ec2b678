// §4.3 / §4.3.1 Gauss-Newton IK on synthetic constraints: convergence from a perturbed prior,
// the prior's and the temporal term's pull, the rotation-vector wrap, too few constraints.
#include "chromocap/ik_solver.h"

#include "ik/ik_gauss_newton.h"
#include "ik_test_scene.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace chromocap {
namespace {

using iktest::kDeg;

IkCovariances scaledDefaults(double priorScale, double temporalScale = 1.0) {
  IkCovariances c = defaultIkCovariances();
  c.prior *= priorScale;
  c.temporal *= temporalScale;
  return c;
}

IkSolver makeSolver(const HandModel& m, const CameraIntrinsics& cam, const IkCovariances& c,
                    int iterations = 5) {
  IkSolverConfig config;
  config.iterations = iterations;
  Result<IkSolver> s = IkSolver::create(m, cam, c, config);
  EXPECT_TRUE(s.isOk()) << s.message();
  return std::move(s.value());
}

struct Case {
  HandPose truth, start;
  std::vector<IkConstraint> constraints;
};

Case makeCase(const HandModel& m, const CameraIntrinsics& cam, std::mt19937& rng) {
  Case c;
  c.truth = iktest::frontalPose(m, rng);
  c.start = iktest::perturb(m, c.truth, rng);
  c.constraints = iktest::syntheticConstraints(m, cam, c.truth, iktest::verticesOnEveryBone(m, 2));
  return c;
}

TEST(IkSolver, ConvergesFromAPerturbedPoseWithAWeakPrior) {
  const HandModel m = HandModel::create();
  for (const CameraIntrinsics& cam : {iktest::pinholeCamera(), iktest::distortedCamera()}) {
    IkSolver solver = makeSolver(m, cam, scaledDefaults(1e4), 10);
    std::mt19937 rng(21);
    double before = 0.0, after = 0.0, pxBefore = 0.0, pxAfter = 0.0;
    for (int trial = 0; trial < 10; ++trial) {
      const Case c = makeCase(m, cam, rng);
      IkProblem p;
      p.prior = c.start;
      p.constraints = c.constraints;
      const IkResult r = solver.solve(p);
      ASSERT_EQ(r.status, IkStatus::kOk);
      EXPECT_EQ(r.constraintsUsed, static_cast<int>(c.constraints.size()));
      EXPECT_LT(r.finalCost, r.initialCost);
      EXPECT_NEAR(r.initialRmsPx, iktest::rmsPx(m, cam, c.start, c.constraints), 1e-3);
      EXPECT_NEAR(r.finalRmsPx, iktest::rmsPx(m, cam, r.pose, c.constraints), 1e-3);
      EXPECT_TRUE(m.withinLimits(r.pose));
      before += iktest::jointErrorMm(m, c.start, c.truth);
      after += iktest::jointErrorMm(m, r.pose, c.truth);
      pxBefore += r.initialRmsPx;
      pxAfter += r.finalRmsPx;
    }
    std::printf("k1 %.2f: joint error %.2f -> %.3f mm, 2-D %.2f -> %.4f px (mean of 10)\n",
                cam.distortion[0], before / 10, after / 10, pxBefore / 10, pxAfter / 10);
    EXPECT_LT(after, before / 20.0);
    EXPECT_LT(pxAfter, pxBefore / 50.0);
  }
}

TEST(IkSolver, FiveIterationsAlreadyRemoveMostOfTheError) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  IkSolver solver = makeSolver(m, cam, scaledDefaults(1e4));  // the default 5 iterations
  std::mt19937 rng(23);
  double before = 0.0, after = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Case c = makeCase(m, cam, rng);
    IkProblem p;
    p.prior = c.start;
    p.constraints = c.constraints;
    const IkResult r = solver.solve(p);
    EXPECT_LE(r.iterations, 5);
    before += iktest::jointErrorMm(m, c.start, c.truth);
    after += iktest::jointErrorMm(m, r.pose, c.truth);
  }
  EXPECT_LT(after, before / 5.0);
}

TEST(IkSolver, AStrongPriorKeepsThePoseNearThePrior) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  IkSolver weak = makeSolver(m, cam, scaledDefaults(1e4));
  IkSolver strong = makeSolver(m, cam, scaledDefaults(1e-6));
  std::mt19937 rng(25);
  for (int trial = 0; trial < 5; ++trial) {
    const Case c = makeCase(m, cam, rng);
    IkProblem p;
    p.prior = c.start;
    p.constraints = c.constraints;
    const IkResult r = strong.solve(p);
    const double moved = iktest::jointErrorMm(m, r.pose, c.start);
    const double gap = iktest::jointErrorMm(m, c.start, c.truth);
    EXPECT_LT(moved, 0.02 * gap) << "trial " << trial;
    EXPECT_GT(iktest::jointErrorMm(m, weak.solve(p).pose, c.start), 0.5 * gap);
  }
}

TEST(IkSolver, TheTemporalTermPullsTowardThePreviousPose) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  std::mt19937 rng(27);
  const HandPose a = iktest::frontalPose(m, rng);
  const HandPose b = iktest::perturb(m, a, rng);
  // No constraints and P = Q: the energy is ||q - a||^2_Q + ||q - b||^2_Q, least at the midpoint.
  IkCovariances equal = defaultIkCovariances();
  equal.temporal = equal.prior;
  IkSolver solver = makeSolver(m, cam, equal, 10);
  IkProblem p;
  p.prior = a;
  p.previous = b;
  const IkResult r = solver.solve(p);
  ASSERT_EQ(r.status, IkStatus::kOk);
  const HandPose mid = interpolatePoses(a, b, 0.5f);
  EXPECT_LT(poseDifference(r.pose, mid).norm(), 1e-3 * poseDifference(a, b).norm() + 1e-4);
  // A stiffer temporal term (P = Q / 100) lands near q_h; with constraints it still pulls.
  equal.temporal = 1e-2 * equal.prior;
  IkSolver sticky = makeSolver(m, cam, equal, 10);
  EXPECT_LT(iktest::jointErrorMm(m, sticky.solve(p).pose, b), 0.05 * iktest::jointErrorMm(m, a, b));
  const std::vector<IkConstraint> cs =
      iktest::syntheticConstraints(m, cam, a, iktest::verticesOnEveryBone(m, 1));
  p.constraints = cs;
  IkProblem noHistory = p;
  noHistory.previous.reset();
  // Measured in P's norm, the term the solver weighs (joint positions need not follow it).
  auto pNorm = [&](const HandPose& q) {
    const PoseTangent e = poseDifference(q, b);
    return std::sqrt(e.dot(defaultIkCovariances().prior.llt().solve(e)));
  };
  const double without = pNorm(solver.solve(noHistory).pose);
  const double with = pNorm(solver.solve(p).pose);
  EXPECT_NEAR(without, pNorm(a), 1e-3);  // the constraints and the prior agree on a
  EXPECT_LT(with, 0.9 * without);
}

TEST(IkSolver, ConvergesAcrossTheRotationVectorWrap) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  IkSolver solver = makeSolver(m, cam, scaledDefaults(1e4), 10);
  std::mt19937 rng(29);
  for (const float offset : {-0.06f, 0.0f, 0.06f}) {
    // The truth a hair below pi about the optical axis (the neutral hand turned), the start
    // 10 degrees further, beyond pi, where its rotation vector has flipped to the other side.
    HandPose truth = iktest::frontalPose(m, rng);
    setPoseRotation(truth, Eigen::Quaternionf(Eigen::AngleAxisf(
                               std::numbers::pi_v<float> - 0.05f + offset, Vec3f(0.05f, -0.03f, 1.0f).normalized())));
    HandPose start = truth;
    setPoseRotation(start, Eigen::Quaternionf(Eigen::AngleAxisf(10.0f * kDeg, Vec3f(0.1f, 0.1f, 1.0f).normalized())) *
                               poseRotation(truth));
    start[dof::kTx] += 12.0f;
    start[dof::kTz] -= 15.0f;
    for (int i = dof::kFirstFinger; i < kDofCount; i += 3) start[i] += 10.0f * kDeg;
    start = m.clampToLimits(start);
    const Vec3f rs = start.segment<3>(dof::kRx), rt = truth.segment<3>(dof::kRx);
    if (offset <= 0.0f) {  // truth below pi, start above it: the rotation vectors point apart
      EXPECT_LT(rs.dot(rt), 0.0f) << "the start should sit across the wrap";
    }
    const std::vector<IkConstraint> cs =
        iktest::syntheticConstraints(m, cam, truth, iktest::verticesOnEveryBone(m, 2));
    IkProblem p;
    p.prior = start;
    p.constraints = cs;
    const IkResult r = solver.solve(p);
    ASSERT_EQ(r.status, IkStatus::kOk);
    EXPECT_LT(iktest::jointErrorMm(m, r.pose, truth), 0.05 * iktest::jointErrorMm(m, start, truth))
        << "offset " << offset;
    EXPECT_LT(r.finalRmsPx, 0.05);
  }
}

TEST(IkSolver, TooFewConstraintsLeaveThePoseAtThePrior) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  IkSolver solver = makeSolver(m, cam, defaultIkCovariances());
  std::mt19937 rng(31);
  const Case c = makeCase(m, cam, rng);
  IkProblem p;
  p.prior = c.start;
  IkResult r = solver.solve(p);
  EXPECT_EQ(r.status, IkStatus::kOk);
  EXPECT_EQ(r.constraintsUsed, 0);
  EXPECT_LT(poseDifference(r.pose, c.start).norm(), 1e-6);
  // Two constraints (four equations for 26 unknowns): the prior holds every direction the two
  // points do not see, so the pose moves little, and well within the prior's spread.
  const std::vector<IkConstraint> two(c.constraints.begin() + 4, c.constraints.begin() + 6);
  p.constraints = two;
  r = solver.solve(p);
  EXPECT_EQ(r.constraintsUsed, 2);
  const PoseTangent moved = poseDifference(r.pose, c.start);
  const PoseCovariance q = defaultIkCovariances().prior;
  const double mahalanobis = std::sqrt(moved.dot(q.llt().solve(moved)));
  EXPECT_LT(mahalanobis, 1.0);
  EXPECT_LT(iktest::jointErrorMm(m, r.pose, c.start), 0.5 * iktest::jointErrorMm(m, c.start, c.truth));
  EXPECT_LT(r.finalRmsPx, r.initialRmsPx);
}

// The normal equations summed over each constraint's non-zero Jacobian columns alone
// (ik_gauss_newton.h) against the dense 26 x 26 products they replace: random poses, vertices
// on every bone, weights, targets and half of them point-to-line. On x86-64 (no fused
// multiply-add) bit for bit; elsewhere Eigen's kernels may fuse, so to 1e-12 relative.
TEST(IkSolver, SparseNormalsAreTheDenseProducts) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::distortedCamera();
  IkKinematics k(m);
  std::mt19937 rng(23);
  const Eigen::Matrix2d information = ikInformation(defaultIkCovariances()).constraint;
  for (int trial = 0; trial < 6; ++trial) {
    const HandPose q = iktest::frontalPose(m, rng);
    k.setPose(q);
    std::vector<IkConstraint> constraints;
    for (const int v : iktest::randomVerticesOnEveryBone(m, 2, rng)) {
      IkConstraint c;
      c.vertex = v;
      c.predicted = cam.project(k.vertex(v)).cast<float>();
      c.observed = c.predicted + Vec2f(iktest::uniform(rng, -6.0f, 6.0f), iktest::uniform(rng, -6.0f, 6.0f));
      c.weight = iktest::uniform(rng, 0.1f, 1.0f);
      if (constraints.size() % 2 == 1) c.normal = Vec2f(iktest::uniform(rng, -1.0f, 1.0f), 0.5f).normalized();
      constraints.push_back(c);
    }
    ik::Normal h = ik::Normal::Zero();
    PoseTangent g = PoseTangent::Zero();
    ik::addConstraintNormals(
        std::span<const IkConstraint>(constraints), cam, information, [&](int v) { return k.vertex(v); },
        [&](int v, const Vec3d& p) {
          return ik::sparsePixelJacobian(projectionJacobian(cam, p), k.vertexJacobian(v), k.vertexDofs(v));
        },
        h, g);
    ik::Normal hd = ik::Normal::Zero();
    PoseTangent gd = PoseTangent::Zero();
    for (const IkConstraint& c : constraints) {
      const Vec3d p = k.vertex(c.vertex);
      PixelJacobian j = projectionJacobian(cam, p) * k.vertexJacobian(c.vertex);
      Vec2d r = c.target().cast<double>() - cam.project(p);
      if (Vec2d n; ik::alongNormal(c, n)) {
        r = n * n.dot(r);
        j = n * (n.transpose() * j);
      }
      const Eigen::Matrix<double, kDofCount, 2> jw = j.transpose() * (static_cast<double>(c.weight) * information);
      hd.noalias() += jw * j;
      gd.noalias() += jw * r;
    }
#if defined(__x86_64__)
    EXPECT_TRUE((h.array() == hd.array()).all()) << "trial " << trial << ", largest difference " << (h - hd).cwiseAbs().maxCoeff();
    EXPECT_TRUE((g.array() == gd.array()).all()) << "trial " << trial;
#else
    EXPECT_LE((h - hd).cwiseAbs().maxCoeff(), 1e-12 * hd.cwiseAbs().maxCoeff()) << "trial " << trial;
    EXPECT_LE((g - gd).cwiseAbs().maxCoeff(), 1e-12 * gd.cwiseAbs().maxCoeff()) << "trial " << trial;
#endif
    EXPECT_GT(hd.cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(IkSolver, RejectsBadInput) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  IkSolverConfig config;
  config.iterations = 0;
  Result<IkSolver> bad = IkSolver::create(m, cam, defaultIkCovariances(), config);
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.message().find("ik.iterations"), std::string::npos);
  IkCovariances notPd = defaultIkCovariances();
  notPd.prior(7, 7) = -1.0;
  bad = IkSolver::create(m, cam, notPd);
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.message().find("prior"), std::string::npos);
  IkSolver solver = makeSolver(m, cam, defaultIkCovariances());
  std::vector<IkConstraint> cs(1);
  cs[0].vertex = static_cast<int>(m.mesh().vertices.size());
  IkProblem p;
  p.constraints = cs;
  EXPECT_EQ(solver.solve(p).status, IkStatus::kBadVertex);
}

}  // namespace
}  // namespace chromocap
