// House rule: the per-frame IK path (correspondences and solve) allocates nothing.
#include "chromocap/ik_correspondences.h"
#include "chromocap/ik_solver.h"

#include "allocation_counter.h"
#include "ik_render_scene.h"
#include "ik_test_scene.h"

#include <gtest/gtest.h>

#include <random>

namespace chromocap {
namespace {

TEST(IkNoAllocation, CorrespondencesAndSolveAllocateNothing) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::distortedCamera();
  Rasterizer rasterizer(cam.width, cam.height);
  iktest::RenderMaps observed(cam), predicted(cam);
  std::mt19937 rng(61);
  const HandPose truth = iktest::frontalPose(m, rng);
  const HandPose prior = iktest::perturb(m, truth, rng);
  observed.render(rasterizer, m, cam, truth);
  predicted.render(rasterizer, m, cam, prior);
  CorrespondenceConfig shape;  // the patch shape on: its ellipses and axis ends too
  shape.shapeWeight = 1.0f;
  Result<CorrespondenceBuilder> builder = CorrespondenceBuilder::create(m.mesh(), cam);
  Result<CorrespondenceBuilder> shaped = CorrespondenceBuilder::create(m.mesh(), cam, shape);
  Result<IkSolver> solver = IkSolver::create(m, cam, defaultIkCovariances());
  ASSERT_TRUE(builder.isOk() && shaped.isOk() && solver.isOk());
  const ImageRegion region = ImageRegion::whole(cam.width, cam.height);
  IkConstraintSet set;
  IkProblem p;
  p.prior = prior;
  p.previous = truth;
  const long before = testing::allocationCount();
  for (int frame = 0; frame < 4; ++frame) {
    CorrespondenceBuilder& b = frame % 2 == 0 ? builder.value() : shaped.value();
    ASSERT_EQ(b.build(predicted.predicted(), observed.ids.view(), region, set),
              CorrespondenceStatus::kOk);
    p.constraints = set.view();
    const IkResult r = solver->solve(p);
    ASSERT_EQ(r.status, IkStatus::kOk);
    ASSERT_GT(r.constraintsUsed, 5);
  }
  EXPECT_EQ(testing::allocationCount(), before);
  // The counter itself works: a vector allocates.
  std::vector<int> v(10);
  EXPECT_GT(testing::allocationCount(), before);
}

}  // namespace
}  // namespace chromocap
