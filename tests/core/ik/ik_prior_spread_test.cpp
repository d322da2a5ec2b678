// ik_prior_spread.h: the prior's per-frame covariance Q + S from the blended neighbours' spread,
// and what it does in the solver (a DOF the neighbours disagree on goes to the temporal term).
#include "chromocap/ik_prior_spread.h"

#include "chromocap/ik_solver.h"
#include "ik_test_scene.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <numbers>

namespace chromocap {
namespace {

constexpr double kPi = std::numbers::pi;

HandPose withRotation(HandPose q, const Mat3d& r) {
  const Eigen::AngleAxisd aa(r);
  q.segment<3>(dof::kRx) = (aa.angle() * aa.axis()).cast<float>();
  return q;
}

HandPose basePose() {
  HandPose q = HandModel::neutralPose();
  q.head<3>() = Vec3f(10.0f, -20.0f, 600.0f);
  return withRotation(q, Mat3d(Eigen::AngleAxisd(0.4, Vec3d(0.3, 1.0, 0.2).normalized())));
}

TEST(IkPriorSpread, NeighboursThatAgreeLeaveQAsItIs) {
  const HandPose q = basePose();
  const std::array<HandPose, 3> same{q, q, q};
  const std::array<float, 3> w{0.5f, 0.3f, 0.2f};
  const PoseCovariance s = neighbourSpread(same, w, q, q);
  EXPECT_LT(s.norm(), 1e-12);
  const PoseCovariance base = defaultIkCovariances().prior;
  const PoseCovariance info = priorInformation(base, s, 1.0);
  EXPECT_LT((info * base - PoseCovariance::Identity()).norm(), 1e-9);
}

TEST(IkPriorSpread, FingerSpreadIsTheWeightedSecondMomentOnThatDofOnly) {
  const HandPose blend = basePose();
  const int d = dof::finger(2, 2);  // middle PIP
  HandPose a = blend, b = blend;
  a[d] += 0.3f;
  b[d] -= 0.1f;  // weights 1 : 3: the blend is their weighted mean (0.25 * 0.3 - 0.75 * 0.1 = 0)
  const std::array<HandPose, 2> poses{a, b};
  const std::array<float, 2> w{1.0f, 3.0f};  // not normalised: the function normalises
  const PoseCovariance s = neighbourSpread(poses, w, blend, blend);
  const double expected = 0.25 * 0.09 + 0.75 * 0.01;
  EXPECT_NEAR(s(d, d), expected, 1e-6);
  PoseCovariance rest = s;
  rest(d, d) = 0.0;
  EXPECT_LT(rest.norm(), 1e-9);
  // Q + S: that DOF's variance grows by S, no other changes.
  const PoseCovariance base = defaultIkCovariances().prior;
  const PoseCovariance c = priorInformation(base, s, 1.0).inverse();
  EXPECT_NEAR(c(d, d), base(d, d) + s(d, d), 1e-9);
  EXPECT_NEAR(c(dof::finger(1, 2), dof::finger(1, 2)), base(dof::finger(1, 2), dof::finger(1, 2)), 1e-9);
  EXPECT_NEAR(priorInformation(base, s, 2.0).inverse()(d, d), base(d, d) + 2.0 * s(d, d), 1e-9);
}

TEST(IkPriorSpread, RotationSpreadTurnsWithThePlacementAndCarriesNoTranslation) {
  const HandPose blend = basePose();
  const Mat3d rb = Eigen::AngleAxisd(blend.segment<3>(dof::kRx).cast<double>().norm(),
                                     blend.segment<3>(dof::kRx).cast<double>().normalized())
                       .toRotationMatrix();
  const double theta = 0.2;
  // Two neighbours turned +-theta about the camera's z from the blend, and shifted: the
  // translation is not the neighbours' to say (the placement sets it from the crop).
  HandPose a = withRotation(blend, Eigen::AngleAxisd(theta, Vec3d::UnitZ()) * rb);
  HandPose b = withRotation(blend, Eigen::AngleAxisd(-theta, Vec3d::UnitZ()) * rb);
  a[dof::kTx] += 30.0f;
  b[dof::kTz] -= 50.0f;
  const std::array<HandPose, 2> poses{a, b};
  const std::array<float, 2> w{1.0f, 1.0f};
  const PoseCovariance unplaced = neighbourSpread(poses, w, blend, blend);
  EXPECT_NEAR(unplaced(dof::kRz, dof::kRz), theta * theta, 1e-6);
  EXPECT_NEAR(unplaced(dof::kRx, dof::kRx) + unplaced(dof::kRy, dof::kRy), 0.0, 1e-6);
  EXPECT_LT(unplaced.topRows<3>().norm() + unplaced.leftCols<3>().norm(), 1e-12);
  // Placed a quarter turn about x: the camera's z of the database frame is the camera's -y.
  const Mat3d place = Eigen::AngleAxisd(kPi / 2, Vec3d::UnitX()).toRotationMatrix();
  const HandPose placed = withRotation(blend, place * rb);
  const PoseCovariance s = neighbourSpread(poses, w, blend, placed);
  EXPECT_NEAR(s(dof::kRy, dof::kRy), theta * theta, 1e-6);
  EXPECT_NEAR(s(dof::kRz, dof::kRz), 0.0, 1e-6);
  EXPECT_LT(s.topRows<3>().norm(), 1e-12);
}

TEST(IkPriorSpread, NoWeightGivesNoSpread) {
  const HandPose q = basePose();
  const std::array<HandPose, 2> poses{q, HandModel::neutralPose()};
  const std::array<float, 2> w{0.0f, 0.0f};
  EXPECT_EQ(neighbourSpread(poses, w, q, q), PoseCovariance::Zero());
  EXPECT_EQ(neighbourSpread({}, {}, q, q), PoseCovariance::Zero());
}

// In the solver, with P = Q and no constraints the answer is the midpoint of q_p and q_h; a
// DOF the neighbours disagree on (Q + S there) goes most of the way to q_h, the others stay at
// the midpoint.
TEST(IkPriorSpread, ADofTheNeighboursDisagreeOnFollowsTheTemporalTerm) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  IkCovariances c = defaultIkCovariances();
  c.temporal = c.prior;
  Result<IkSolver> solver = IkSolver::create(m, cam, c, IkSolverConfig{10, 3});
  ASSERT_TRUE(solver.isOk()) << solver.message();
  const int d = dof::finger(3, 0), other = dof::finger(1, 0);
  HandPose prior = basePose(), previous = prior;
  prior[d] = 0.8f;
  previous[d] = 0.2f;
  prior[other] = 0.8f;
  previous[other] = 0.2f;
  HandPose n1 = prior, n2 = prior;
  n1[d] += 0.5f;
  n2[d] -= 0.5f;  // spread 0.25 rad^2 on d: four times Q's 0.0625
  const std::array<HandPose, 2> poses{n1, n2};
  const std::array<float, 2> w{1.0f, 1.0f};
  const PoseCovariance info = priorInformation(c.prior, neighbourSpread(poses, w, prior, prior), 1.0);
  IkProblem p;
  p.prior = prior;
  p.previous = previous;
  p.priorInformation = &info;
  const IkResult r = solver->solve(p);
  ASSERT_EQ(r.status, IkStatus::kOk);
  // Weights 1 / (Q + S) and 1 / P: the DOF lands at prior + (previous - prior) * (Q + S) / (Q + S + P).
  EXPECT_NEAR(r.pose[d], 0.8f - 0.6f * (0.3125f / 0.375f), 1e-3f);
  EXPECT_NEAR(r.pose[other], 0.5f, 1e-3f);
  p.priorInformation = nullptr;  // the solver's own Q
  EXPECT_NEAR(solver->solve(p).pose[d], 0.5f, 1e-3f);
}

}  // namespace
}  // namespace chromocap
