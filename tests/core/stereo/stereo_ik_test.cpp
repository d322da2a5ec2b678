// Two-view §4.3 IK (stereo_ik_solver.h): the analytic pixel Jacobians of both views against
// central differences, convergence on synthetic two-view centroids, depth fixed by the second
// view where one leaves it to the prior, the time-offset lag, and no allocation per solve.
#include "chromocap/stereo_ik_solver.h"

#include "chromocap/stereo_rig.h"
#include "ik_test_scene.h"
#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <random>

namespace chromocap {
namespace {

using iktest::kDeg;

StereoCamera distortedRig() {
  StereoCamera rig = convergentStereoRig(iktest::distortedCamera(), 300.0, 500.0);
  rig.camera.fx = 640.0;
  rig.camera.cx = 330.0;
  rig.camera.distortion = {-0.21, 0.05, -0.0008, 0.0011, 0.0};
  return rig;
}

PoseTangent someLag() {
  PoseTangent lag = PoseTangent::Zero();
  lag.segment<3>(dof::kTx) = Vec3d(8.0, -5.0, 6.0);
  lag.segment<3>(dof::kRx) = Vec3d(0.03, -0.02, 0.04);
  for (int i = dof::kFirstFinger; i < kDofCount; i += 3) lag[i] = 0.05;
  return lag;
}

// Pixel of vertex v in `view` with the pose stepped by d in the tangent at q.
Vec2d pixelAt(TwoViewKinematics& k, const HandPose& q, const PoseTangent& lag, const PoseTangent& d,
              int view, int v) {
  k.setPose(applyTangent(q, d), lag);
  return k.camera(view).project(k.point(view, v));
}

TEST(StereoIk, ViewPointsAreTheModelsPoseInEachCamera) {
  const HandModel m = HandModel::create();
  const StereoCamera rig = distortedRig();
  TwoViewKinematics k(m, iktest::distortedCamera(), rig);
  std::mt19937 rng(5);
  PosedMesh posed, lagged;
  for (int trial = 0; trial < 3; ++trial) {
    const HandPose q = iktest::randomPose(m, rng);
    k.setPose(q, someLag());
    m.pose(q, posed);
    m.pose(applyTangent(q, someLag()), lagged);
    for (int v = 0; v < k.vertexCount(); v += 11) {
      const auto i = static_cast<std::size_t>(v);
      EXPECT_LT((k.point(0, v) - posed.vertices[i].cast<double>()).norm(), 1e-3);
      EXPECT_LT((k.point(1, v) - pointInSecondCamera(rig, lagged.vertices[i].cast<double>())).norm(), 1e-3);
    }
  }
}

TEST(StereoIk, PixelJacobiansOfBothViewsMatchCentralDifferences) {
  const HandModel m = HandModel::create();
  const StereoCamera rig = distortedRig();
  TwoViewKinematics k(m, iktest::distortedCamera(), rig);
  std::mt19937 rng(13);
  int checked = 0;
  for (const PoseTangent& lag : {PoseTangent(PoseTangent::Zero()), someLag()}) {
    for (int trial = 0; trial < 4; ++trial) {
      const HandPose q = iktest::frontalPose(m, rng);
      for (const int v : iktest::randomVerticesOnEveryBone(m, 2, rng)) {
        for (int view = 0; view < kStereoViewCount; ++view) {
          k.setPose(q, lag);
          const PixelJacobian j = k.pixelJacobian(view, v);
          double scale = 0.0;
          for (int c = 0; c < kDofCount; ++c) scale = std::max(scale, j.col(c).norm());
          for (int c = 0; c < kDofCount; ++c) {
            const double eps = c < dof::kRx ? 0.05 : 1e-3;  // the pose is float
            PoseTangent d = PoseTangent::Zero();
            d[c] = eps;
            const Vec2d numeric = (pixelAt(k, q, lag, d, view, v) - pixelAt(k, q, lag, -d, view, v)) / (2.0 * eps);
            EXPECT_LE((j.col(c) - numeric).norm(), 1e-2 * numeric.norm() + 1e-3 * scale)
                << "view " << view << " vertex " << v << " dof " << c << " lag " << lag.norm() << "\n"
                << j.col(c).transpose() << "\n" << numeric.transpose();
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 2 * 4 * kBoneCount * 2 * kStereoViewCount * kDofCount);
}

struct TwoViewCase {
  HandPose truth, start;
  std::vector<IkConstraint> first, second;
};

// Constraints of both views from the truth (camera 2 at truth (+) lag), with pixel noise.
TwoViewCase makeCase(const HandModel& m, const CameraIntrinsics& cam, const StereoCamera& rig, std::mt19937& rng,
                     float noisePx, const PoseTangent& lag, float depthOffsetMm) {
  TwoViewCase c;
  c.truth = iktest::frontalPose(m, rng);
  c.start = iktest::perturb(m, c.truth, rng);
  c.start[dof::kTz] += depthOffsetMm;
  TwoViewKinematics k(m, cam, rig);
  k.setPose(c.truth, lag);
  std::normal_distribution<float> noise(0.0f, noisePx);
  for (const int v : iktest::verticesOnEveryBone(m, 1)) {
    for (int view = 0; view < kStereoViewCount; ++view) {
      IkConstraint ic;
      ic.vertex = v;
      ic.observed = k.camera(view).project(k.point(view, v)).cast<float>() + Vec2f(noise(rng), noise(rng));
      (view == 0 ? c.first : c.second).push_back(ic);
    }
  }
  return c;
}

StereoIkSolver makeSolver(const HandModel& m, const CameraIntrinsics& cam, const StereoCamera& rig,
                          double priorScale, int iterations) {
  IkCovariances cov = defaultIkCovariances();
  cov.prior *= priorScale;
  IkSolverConfig config;
  config.iterations = iterations;
  Result<StereoIkSolver> s = StereoIkSolver::create(m, cam, rig, cov, config);
  EXPECT_TRUE(s.isOk()) << s.message();
  return std::move(s.value());
}

double depthError(const HandModel& m, const HandPose& a, const HandPose& b) {
  Joints3 ja, jb;
  m.forwardKinematics(a, ja);
  m.forwardKinematics(b, jb);
  return std::abs(static_cast<double>(ja[0].z() - jb[0].z()));
}

TEST(StereoIk, ConvergesFromAPerturbedPoseOnTwoViewCentroids) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::distortedCamera();
  const StereoCamera rig = distortedRig();
  StereoIkSolver solver = makeSolver(m, cam, rig, 1e4, 10);
  std::mt19937 rng(31);
  double before = 0.0, after = 0.0;
  for (int trial = 0; trial < 8; ++trial) {
    const TwoViewCase c = makeCase(m, cam, rig, rng, 0.0f, PoseTangent::Zero(), 40.0f);
    StereoIkProblem p;
    p.prior = c.start;
    p.views[0].constraints = c.first;
    p.views[1].constraints = c.second;
    const IkResult r = solver.solve(p);
    ASSERT_EQ(r.status, IkStatus::kOk);
    EXPECT_EQ(r.constraintsUsed, static_cast<int>(c.first.size() + c.second.size()));
    EXPECT_LT(r.finalRmsPx, 0.05);
    before += iktest::jointErrorMm(m, c.start, c.truth);
    after += iktest::jointErrorMm(m, r.pose, c.truth);
  }
  std::printf("two views: joint error %.2f -> %.4f mm (mean of 8)\n", before / 8, after / 8);
  EXPECT_LT(after / 8, 0.05);
  EXPECT_GT(before / 8, 20.0);
}

// With the default prior and 2 px of centroid noise, one camera recovers depth only from the
// hand's apparent size (a depth change moves each vertex along its own ray, a little toward the
// image centre); the second camera sees the same change across its image (the baseline's
// disparity) and fixes depth better, against the same prior Q pulling toward the 40 mm error.
TEST(StereoIk, TheSecondViewFixesTheDepthOneViewLeavesToThePrior) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  const StereoCamera rig = convergentStereoRig(cam, 300.0, 500.0);
  StereoIkSolver solver = makeSolver(m, cam, rig, 1.0, 5);
  std::mt19937 rng(37);
  double mono = 0.0, stereo = 0.0, start = 0.0;
  const int trials = 10;
  for (int trial = 0; trial < trials; ++trial) {
    const TwoViewCase c = makeCase(m, cam, rig, rng, 2.0f, PoseTangent::Zero(), 40.0f);
    StereoIkProblem p;
    p.prior = c.start;
    p.views[0].constraints = c.first;
    const IkResult one = solver.solve(p);
    p.views[1].constraints = c.second;
    const IkResult two = solver.solve(p);
    start += depthError(m, c.start, c.truth);
    mono += depthError(m, one.pose, c.truth);
    stereo += depthError(m, two.pose, c.truth);
  }
  std::printf("wrist depth error: start %.1f mm, one view %.1f mm, two views %.2f mm (mean of %d)\n",
              start / trials, mono / trials, stereo / trials, trials);
  // Measured: 40.1 mm at the start, 7.1 mm with one view, 2.6 mm with two.
  EXPECT_GT(mono / trials, 5.0);
  EXPECT_LT(stereo / trials, 4.0);
  EXPECT_LT(stereo, mono / 2.0);
}

// Camera 2 saw the hand later: its centroids belong to truth (+) lag. Solved with that lag the
// camera-1 pose is recovered; ignoring it leaves the mismatch in the pose.
TEST(StereoIk, TheLagCarriesCameraTwosConstraintsToItsTime) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  const StereoCamera rig = convergentStereoRig(cam, 300.0, 500.0);
  StereoIkSolver solver = makeSolver(m, cam, rig, 1e4, 10);
  std::mt19937 rng(41);
  double with = 0.0, without = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const TwoViewCase c = makeCase(m, cam, rig, rng, 0.0f, someLag(), 20.0f);
    StereoIkProblem p;
    p.prior = c.start;
    p.views[0].constraints = c.first;
    p.views[1].constraints = c.second;
    without += iktest::jointErrorMm(m, solver.solve(p).pose, c.truth);
    p.lag = someLag();
    with += iktest::jointErrorMm(m, solver.solve(p).pose, c.truth);
  }
  std::printf("joint error with camera 2 lagging: %.3f mm compensated, %.2f mm ignored\n", with / 6, without / 6);
  EXPECT_LT(with / 6, 0.1);
  EXPECT_GT(without / 6, 2.0);
}

TEST(StereoIk, BadInputIsRejected) {
  const HandModel m = HandModel::create();
  StereoCamera rig = convergentStereoRig(CameraIntrinsics{});
  rig.camera.fx = 0.0;
  Result<StereoIkSolver> bad = StereoIkSolver::create(m, CameraIntrinsics{}, rig, defaultIkCovariances());
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.message().find("camera2"), std::string::npos) << bad.message();
  StereoIkSolver solver = makeSolver(m, CameraIntrinsics{}, convergentStereoRig(CameraIntrinsics{}), 1.0, 5);
  IkConstraint outside;
  outside.vertex = 1 << 30;
  StereoIkProblem p;
  p.views[1].constraints = std::span<const IkConstraint>(&outside, 1);
  EXPECT_EQ(solver.solve(p).status, IkStatus::kBadVertex);
}

TEST(StereoIk, SolveAllocatesNothing) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::distortedCamera();
  const StereoCamera rig = distortedRig();
  StereoIkSolver solver = makeSolver(m, cam, rig, 1.0, 5);
  std::mt19937 rng(43);
  const TwoViewCase c = makeCase(m, cam, rig, rng, 0.5f, someLag(), 30.0f);
  StereoIkProblem p;
  p.prior = c.start;
  p.previous = c.truth;
  p.lag = someLag();
  p.views[0].constraints = c.first;
  p.views[1].constraints = c.second;
  const long before = testing::allocationCount();
  const IkResult r = solver.solve(p);
  EXPECT_EQ(testing::allocationCount(), before);
  EXPECT_EQ(r.status, IkStatus::kOk);
}

}  // namespace
}  // namespace chromocap
