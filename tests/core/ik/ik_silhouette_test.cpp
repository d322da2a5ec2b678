// Silhouette constraints (ik_silhouette.h) on rendered maps: where the outline is, what the
// constraints say, that they turn a wrong rotation back better than the centroids alone, and
// that a glove-coloured object glued to the outline pulls by no more than the cap.
#include "chromocap/ik_silhouette.h"

#include "chromocap/ik_solver.h"
#include "chromocap/pose_math.h"
#include "allocation_counter.h"
#include "rendered_pose.h"
#include "ik_render_scene.h"
#include "ik_test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <random>

namespace chromocap {
namespace {

using iktest::kDeg;
using iktest::RenderMaps;

float rotationErrorDeg(const HandPose& a, const HandPose& b) {
  return poseRotation(a).angularDistance(poseRotation(b)) / kDeg;
}

class IkSilhouette : public ::testing::Test {
 protected:
  IkSilhouette()
      : model_(HandModel::create()),
        camera_(iktest::distortedCamera()),
        rasterizer_(camera_.width, camera_.height),
        observed_(camera_),
        predicted_(camera_) {}

  // A loose fist 450-550 mm away, turned up to 40° about a random axis (few patches pin the
  // rotation: the case the term is for).
  HandPose fist(std::mt19937& rng) const {
    HandPose q = HandModel::neutralPose();
    q[dof::kTx] = iktest::uniform(rng, -20.0f, 20.0f);
    q[dof::kTy] = iktest::uniform(rng, -20.0f, 20.0f);
    q[dof::kTz] = iktest::uniform(rng, 450.0f, 550.0f);
    for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const float a = iktest::uniform(rng, 0.3f, 0.7f);
      q[i] = (1.0f - a) * model_.lowerLimits()[k] + a * model_.upperLimits()[k];
    }
    std::normal_distribution<float> n(0.0f, 1.0f);
    const Vec3f axis = Vec3f(n(rng), n(rng), n(rng)).normalized();
    setPoseRotation(q, Eigen::Quaternionf(Eigen::AngleAxisf(iktest::uniform(rng, 0.0f, 40.0f) * kDeg, axis)) *
                           poseRotation(q));
    return model_.clampToLimits(q);
  }
  // q turned by `deg` about a random axis through its posed mesh's centroid (the crop puts the
  // hand where it is seen; what the prior gets wrong is the turn).
  HandPose turned(const HandPose& q, float deg, std::mt19937& rng) const {
    return testing::turnedAboutCentroid(model_, q, deg, rng);
  }
  SilhouetteBuilder silhouette(const SilhouetteConfig& config) const {
    Result<SilhouetteBuilder> b = SilhouetteBuilder::create(model_.mesh(), camera_, config);
    EXPECT_TRUE(b.isOk()) << b.message();
    return std::move(b.value());
  }
  ImageRegion whole() const { return ImageRegion::whole(camera_.width, camera_.height); }

  // The tracker's loop: `rounds` times render the estimate, correspond (centroids, and the
  // outline when `outline` is set), solve from there with the same prior.
  HandPose refine(const HandPose& prior, const SilhouetteBuilder* outline, int rounds) {
    Result<CorrespondenceBuilder> centroids = CorrespondenceBuilder::create(model_.mesh(), camera_);
    Result<IkSolver> solver = IkSolver::create(model_, camera_, defaultIkCovariances());
    EXPECT_TRUE(centroids.isOk() && solver.isOk());
    HandPose q = prior;
    std::array<IkConstraint, kPatchCount + kMaxSilhouettePoints> all{};
    for (int round = 0; round < rounds; ++round) {
      predicted_.render(rasterizer_, model_, camera_, q);
      IkConstraintSet set;
      EXPECT_EQ(centroids->build(predicted_.predicted(), observed_.ids.view(), whole(), set),
                CorrespondenceStatus::kOk);
      std::copy_n(set.items.begin(), set.count, all.begin());
      int n = set.count;
      if (outline != nullptr)
        n += outline->build(predicted_.predicted(), observed_.ids.view(), whole(),
                            std::span<IkConstraint>(all).subspan(static_cast<std::size_t>(set.count)));
      IkProblem p;
      p.prior = prior;
      p.start = q;
      p.constraints = std::span<const IkConstraint>(all.data(), static_cast<std::size_t>(n));
      const IkResult r = solver->solve(p);
      EXPECT_EQ(r.status, IkStatus::kOk);
      q = r.pose;
    }
    return q;
  }

  HandModel model_;
  CameraIntrinsics camera_;
  Rasterizer rasterizer_;
  RenderMaps observed_, predicted_;
};

TEST_F(IkSilhouette, ConstraintsSitOnThePredictedOutlineAndPointAtTheObservedOne) {
  std::mt19937 rng(3);
  const HandPose truth = fist(rng);
  observed_.render(rasterizer_, model_, camera_, truth);
  predicted_.render(rasterizer_, model_, camera_, turned(truth, 10.0f, rng));
  SilhouetteConfig config;
  config.weight = 0.5f;
  const SilhouetteBuilder b = silhouette(config);
  std::array<IkConstraint, kMaxSilhouettePoints> out{};
  const int n = b.build(predicted_.predicted(), observed_.ids.view(), whole(), out);
  EXPECT_GE(n, config.points / 2);
  EXPECT_LE(n, config.points);
  const ConstIdImageView pred = predicted_.ids.view(), obs = observed_.ids.view();
  for (int i = 0; i < n; ++i) {
    const IkConstraint& c = out[static_cast<std::size_t>(i)];
    const int x = static_cast<int>(c.predicted.x()), y = static_cast<int>(c.predicted.y());
    // On the predicted outline: a glove pixel with a background 4-neighbour.
    ASSERT_NE(pred.at(x, y), 0);
    EXPECT_TRUE(pred.at(x - 1, y) == 0 || pred.at(x + 1, y) == 0 || pred.at(x, y - 1) == 0 ||
                pred.at(x, y + 1) == 0);
    // The target is an observed glove pixel within the cap, with background just beyond it.
    const float d = (c.observed - c.predicted).norm();
    EXPECT_LE(d, config.maxDistancePx + 1e-3f);
    const int ox = static_cast<int>(std::lround(c.observed.x())), oy = static_cast<int>(std::lround(c.observed.y()));
    EXPECT_NE(obs.at(ox, oy), 0) << "constraint " << i;
    EXPECT_EQ(c.weight, config.weight);
    // The vertex's projection is the offset from the outline pixel, a few pixels at most.
    const Vec2d px = camera_.project(predicted_.posed.vertices[static_cast<std::size_t>(c.vertex)].cast<double>());
    EXPECT_LT((px.cast<float>() - (c.predicted + c.offset)).norm(), 1e-3f);
    EXPECT_LT(c.offset.norm(), 16.0f) << "constraint " << i;
  }
  // The same pose observed: every constraint says "stay" (displacement 0).
  observed_.render(rasterizer_, model_, camera_, truth);
  predicted_.render(rasterizer_, model_, camera_, truth);
  const int same = b.build(predicted_.predicted(), observed_.ids.view(), whole(), out);
  EXPECT_GE(same, config.points / 2);
  for (int i = 0; i < same; ++i)
    EXPECT_LT((out[static_cast<std::size_t>(i)].observed - out[static_cast<std::size_t>(i)].predicted).norm(), 1e-3f);
}

// Loose fists, the prior the truth turned 15° about a random axis: three rounds of the
// tracker's loop with the outline beside the centroids end nearer the true rotation.
// Both samplings: scan order with the hard cap, and rays with the smooth cap.
TEST_F(IkSilhouette, RecoversARotatedPriorBetterThanCentroidsAlone) {
  for (const bool rays : {false, true}) {
  SilhouetteConfig config;
  config.weight = 0.5f;
  if (rays) config.sampling = SilhouetteSampling::kRays, config.smoothCap = true;
  const SilhouetteBuilder outline = silhouette(config);
  std::mt19937 rng(11);
  double before = 0.0, centroidsOnly = 0.0, withOutline = 0.0, jointCentroids = 0.0, jointOutline = 0.0;
  constexpr int kScenes = 8;
  for (int scene = 0; scene < kScenes; ++scene) {
    const HandPose truth = fist(rng);
    const HandPose prior = turned(truth, 15.0f, rng);
    observed_.render(rasterizer_, model_, camera_, truth);
    const HandPose a = refine(prior, nullptr, 3);
    const HandPose b = refine(prior, &outline, 3);
    std::printf("scene %d: rotation %.1f deg -> centroids %.1f, + outline %.1f; joints %.1f -> %.1f mm\n",
                scene, rotationErrorDeg(prior, truth), rotationErrorDeg(a, truth), rotationErrorDeg(b, truth),
                iktest::jointErrorMm(model_, a, truth), iktest::jointErrorMm(model_, b, truth));
    before += rotationErrorDeg(prior, truth);
    centroidsOnly += rotationErrorDeg(a, truth);
    withOutline += rotationErrorDeg(b, truth);
    jointCentroids += iktest::jointErrorMm(model_, a, truth);
    jointOutline += iktest::jointErrorMm(model_, b, truth);
  }
  std::printf("%s: mean rotation error %.2f deg -> centroids %.2f, + outline %.2f; joints %.2f -> %.2f mm\n",
              rays ? "rays, smooth cap" : "scan, hard cap", before / kScenes, centroidsOnly / kScenes, withOutline / kScenes, jointCentroids / kScenes,
              jointOutline / kScenes);
  // x86-64: 3.04 -> 2.12 deg (0.70x), joints 3.48 -> 2.23 mm; rays: 2.09 deg, 2.35 mm.
  EXPECT_LT(withOutline, 0.85 * centroidsOnly);
  EXPECT_LT(jointOutline, 0.9 * jointCentroids);
  }
}

// A glove-coloured object glued to the hand's outline (a band along one side, in an id the
// prediction does not show, so only the outline term sees it): with the prior at the truth the
// hand moves by no more than the cap, and a band wider than the cap pulls only where its ends
// meet the outline (x86-64: 4 px band 2.3-3.5 px, 30 px band 0-1.6 px).
TEST_F(IkSilhouette, AnObjectGluedToTheOutlinePullsNoMoreThanTheCap) {
  for (const bool rays : {false, true}) {
  SilhouetteConfig config;
  config.weight = 1.0f;
  if (rays) config.sampling = SilhouetteSampling::kRays, config.smoothCap = true;
  const SilhouetteBuilder outline = silhouette(config);
  std::mt19937 rng(5);
  for (int scene = 0; scene < 4; ++scene) {
    const HandPose truth = fist(rng);
    observed_.render(rasterizer_, model_, camera_, truth);
    const Image<std::uint8_t> clean = observed_.ids;
    std::array<bool, kPatchCount + 1> shown{};
    int x0 = camera_.width, x1 = 0, y0 = camera_.height, y1 = 0;
    for (int y = 0; y < camera_.height; ++y)
      for (int x = 0; x < camera_.width; ++x)
        if (const std::uint8_t id = clean.at(x, y); id != 0) {
          shown[id] = true;
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    std::uint8_t objectId = 0;
    for (int p = 1; p <= kPatchCount && objectId == 0; ++p)
      if (!shown[static_cast<std::size_t>(p)]) objectId = static_cast<std::uint8_t>(p);
    ASSERT_NE(objectId, 0) << "every patch shows";
    const HandPose clear = refine(truth, &outline, 2);
    Joints3 clearJoints;
    model_.forwardKinematics(clear, clearJoints);
    for (const int band : {4, 30}) {
      observed_.ids = clean;
      // Left of the leftmost glove pixel of each row in the middle half of the hand's height.
      for (int y = y0 + (y1 - y0) / 4; y <= y1 - (y1 - y0) / 4; ++y) {
        int left = -1;
        for (int x = 0; x < camera_.width && left < 0; ++x)
          if (clean.at(x, y) != 0) left = x;
        for (int x = std::max(0, left - band); left > 0 && x < left; ++x) observed_.ids.at(x, y) = objectId;
      }
      const HandPose pulled = refine(truth, &outline, 2);
      Joints3 joints;
      model_.forwardKinematics(pulled, joints);
      float worst = 0.0f;
      for (std::size_t j = 0; j < joints.size(); ++j) {
        const Vec2d a = camera_.project(joints[j].cast<double>()), b = camera_.project(clearJoints[j].cast<double>());
        worst = std::max(worst, static_cast<float>((a - b).norm()));
      }
      std::printf("%s scene %d, band %d px: joints move up to %.2f px\n", rays ? "rays" : "scan", scene, band, worst);
      if (band < config.maxDistancePx) {
        EXPECT_LE(worst, config.maxDistancePx) << "scene " << scene;
      } else {
        EXPECT_LE(worst, 0.5f * config.maxDistancePx) << "scene " << scene;  // only its corners
      }
    }
  }
}
}

TEST_F(IkSilhouette, OutsideTheRegionNothingIsRead) {
  std::mt19937 rng(9);
  const HandPose truth = fist(rng);
  observed_.render(rasterizer_, model_, camera_, truth);
  predicted_.render(rasterizer_, model_, camera_, turned(truth, 10.0f, rng));
  SilhouetteConfig config;
  config.weight = 0.5f;
  const SilhouetteBuilder b = silhouette(config);
  std::array<IkConstraint, kMaxSilhouettePoints> out{};
  const ImageRegion region{camera_.width / 2, 0, camera_.width, camera_.height};
  const int n = b.build(predicted_.predicted(), observed_.ids.view(), region, out);
  for (int i = 0; i < n; ++i) {
    const IkConstraint& c = out[static_cast<std::size_t>(i)];
    EXPECT_GE(c.predicted.x(), region.x0 + SilhouetteBuilder::kBorderPx);
    EXPECT_GE(c.observed.x(), region.x0 - 0.5f);
  }
  // A region that misses the hand gives nothing; so does a wrong-sized map.
  EXPECT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), ImageRegion{0, 0, 20, 20}, out), 0);
  Image<std::uint8_t> small(10, 10);
  EXPECT_EQ(b.build(predicted_.predicted(), small.view(), whole(), out), 0);
}

TEST_F(IkSilhouette, BadSettingsAreNamed) {
  SilhouetteConfig c;
  c.weight = 2.0f;
  EXPECT_NE(c.validate().message().find("silhouette.weight"), std::string::npos);
  c = {};
  c.points = 0;
  EXPECT_NE(c.validate().message().find("silhouette.points"), std::string::npos);
  c = {};
  c.maxDistancePx = 0.0f;
  EXPECT_NE(c.validate().message().find("silhouette.max_distance_px"), std::string::npos);
  EXPECT_FALSE(SilhouetteBuilder::create(model_.mesh(), camera_, c).isOk());
  EXPECT_FALSE(SilhouetteConfig{}.enabled());
}

TEST_F(IkSilhouette, BuildAllocatesNothing) {
  std::mt19937 rng(13);
  const HandPose truth = fist(rng);
  observed_.render(rasterizer_, model_, camera_, truth);
  predicted_.render(rasterizer_, model_, camera_, turned(truth, 10.0f, rng));
  for (const bool rays : {false, true}) {
    SilhouetteConfig config;
    config.weight = 0.5f;
    if (rays) config.sampling = SilhouetteSampling::kRays, config.smoothCap = true;
    const SilhouetteBuilder b = silhouette(config);
    std::array<IkConstraint, kMaxSilhouettePoints> out{};
    const long before = testing::allocationCount();
    int n = 0;
    for (int i = 0; i < 3; ++i) n += b.build(predicted_.predicted(), observed_.ids.view(), whole(), out);
    EXPECT_EQ(testing::allocationCount(), before) << (rays ? "rays" : "scan");
    EXPECT_GT(n, 0) << (rays ? "rays" : "scan");
  }
}

}  // namespace
}  // namespace chromocap
