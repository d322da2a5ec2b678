// RotationSearch (§4.3 / §5.3.4, rotation_search.h): among turns of the prior, the one whose
// rendering matches the classified colours best is the answer, and the search allocates nothing.
#include "tracker/rotation_search.h"

#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <cstdio>
#include <numbers>
#include <random>

namespace chromocap::tracking {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

float rotationErrorDeg(const HandPose& a, const HandPose& b) {
  return poseRotation(a).angularDistance(poseRotation(b)) / kDeg;
}

// A hand 450 mm away, fingers half curled (a loose fist: the case the search is for).
struct Scene {
  HandModel model = HandModel::create();
  CameraIntrinsics camera;
  Garment garment = defaultGlove();
  Image<std::uint8_t> colours{camera.width, camera.height};

  HandPose truth(std::mt19937& rng) const {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    HandPose q = HandModel::neutralPose();
    q[dof::kTx] = -20.0f + 40.0f * u(rng);
    q[dof::kTy] = -20.0f + 40.0f * u(rng);
    q[dof::kTz] = 450.0f;
    for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const float a = 0.3f + 0.4f * u(rng);
      q[i] = (1.0f - a) * model.lowerLimits()[k] + a * model.upperLimits()[k];
    }
    const Vec3f axis = Vec3f(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f).normalized();
    setPoseRotation(q, Eigen::Quaternionf(Eigen::AngleAxisf(40.0f * kDeg * u(rng), axis)) * poseRotation(q));
    return model.clampToLimits(q);
  }
  // The classified colours of a frame showing `q`: its rendering, patch ids mapped to colours.
  void observe(const HandPose& q) {
    PosedMesh posed;
    model.pose(q, posed);
    Rasterizer r(camera.width, camera.height);
    ASSERT_EQ(r.render(model.mesh(), posed, camera, {colours.view(), {}, {}}), RenderStatus::kOk);
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x) {
        std::uint8_t& id = colours.at(x, y);
        if (id != kBackground) id = garment.patchColour[static_cast<std::size_t>(id - 1)];
      }
  }
  // The prior: the truth turned by `deg` about a random axis through the posed mesh's
  // centroid (the crop places the hand where it is seen, so what the prior gets wrong is the
  // turn about what is seen, not the wrist's place).
  HandPose turned(const HandPose& q, float deg, std::mt19937& rng) const {
    std::normal_distribution<float> n(0.0f, 1.0f);
    PosedMesh posed;
    model.pose(q, posed);
    Vec3f c = Vec3f::Zero();
    for (const Vec3f& v : posed.vertices) c += v;
    c /= static_cast<float>(posed.vertices.size());
    const Eigen::Quaternionf turn(Eigen::AngleAxisf(deg * kDeg, Vec3f(n(rng), n(rng), n(rng)).normalized()));
    HandPose p = q;
    setPoseRotation(p, turn * poseRotation(q));
    p.segment<3>(dof::kTx) = c + turn * (q.segment<3>(dof::kTx) - c);
    return p;
  }
};

constexpr ImageRegion kRegion{160, 80, 480, 400};

TEST(RotationSearch, TurnsAWrongPriorTowardTheObservedRotation) {
  Scene s;
  RotationSearch search(s.model, s.camera, s.garment, {12.0f, 2, 2});
  std::mt19937 rng(7);
  float before = 0.0f, after = 0.0f;
  constexpr int kScenes = 8;
  for (int i = 0; i < kScenes; ++i) {
    const HandPose truth = s.truth(rng);
    s.observe(truth);
    const HandPose prior = s.turned(truth, 15.0f, rng);
    const HandPose& best = search.search(prior, std::nullopt, s.colours.view(), kRegion);
    EXPECT_LE(search.bestCost(), search.priorCost());
    std::printf("scene %d: %.1f -> %.1f deg, cost %d -> %d, candidate %d\n", i, rotationErrorDeg(prior, truth),
                rotationErrorDeg(best, truth), search.priorCost(), search.bestCost(), search.bestCandidate());
    // The fingers are the prior's: the search turns the hand, nothing else.
    EXPECT_EQ(best.segment<20>(dof::kFirstFinger), prior.segment<20>(dof::kFirstFinger));
    before += rotationErrorDeg(prior, truth);
    after += rotationErrorDeg(best, truth);
  }
  before /= kScenes;
  after /= kScenes;
  EXPECT_NEAR(before, 15.0f, 0.01f);
  EXPECT_LT(after, 0.6f * before) << "mean rotation error " << before << " -> " << after << " deg";
}

TEST(RotationSearch, KeepsAPriorThatIsRightAndTakesTheRightHistory) {
  Scene s;
  RotationSearch search(s.model, s.camera, s.garment, {12.0f, 2, 2});
  std::mt19937 rng(11);
  const HandPose truth = s.truth(rng);
  s.observe(truth);
  // The truth itself: nothing renders closer, so q_p comes back unchanged (a tie keeps it).
  EXPECT_EQ(search.search(truth, std::nullopt, s.colours.view(), kRegion), truth);
  EXPECT_EQ(search.bestCandidate(), 0);
  // A prior 20° off with the right rotation in the history: the history's rotation wins.
  const HandPose prior = s.turned(truth, 20.0f, rng);
  const HandPose& best = search.search(prior, truth, s.colours.view(), kRegion);
  EXPECT_EQ(search.bestCandidate(), 1);
  EXPECT_LT(rotationErrorDeg(best, truth), 0.5f);
  // A region outside the frame: nothing to compare, the prior is the answer.
  EXPECT_EQ(search.search(prior, truth, s.colours.view(), ImageRegion{700, 500, 800, 600}), prior);
}

TEST(RotationSearch, SearchAllocatesNothing) {
  Scene s;
  RotationSearch search(s.model, s.camera, s.garment, {12.0f, 3, 2});
  std::mt19937 rng(3);
  const HandPose truth = s.truth(rng);
  s.observe(truth);
  const HandPose prior = s.turned(truth, 15.0f, rng);
  (void)search.search(prior, truth, s.colours.view(), kRegion);
  const long before = testing::allocationCount();
  for (int i = 0; i < 3; ++i) (void)search.search(prior, truth, s.colours.view(), kRegion);
  EXPECT_EQ(testing::allocationCount(), before);
}

}  // namespace
}  // namespace chromocap::tracking
