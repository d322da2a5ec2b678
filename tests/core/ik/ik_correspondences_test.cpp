// §4.3 correspondences on rendered id maps (Figure 4-7): the constraints, their visibility and
// region rules, and the pose they pull toward the truth.
#include "chromocap/ik_correspondences.h"

#include "chromocap/ik_patch_shape.h"
#include "chromocap/ik_solver.h"
#include "chromocap/pose_math.h"
#include "ik_render_scene.h"
#include "ik_test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <set>

namespace chromocap {
namespace {

using iktest::RenderMaps;

class IkCorrespondences : public ::testing::Test {
 protected:
  IkCorrespondences()
      : model_(HandModel::create()),
        camera_(iktest::distortedCamera()),
        rasterizer_(camera_.width, camera_.height),
        observed_(camera_),
        predicted_(camera_) {}

  void renderScene(std::uint32_t seed) {
    std::mt19937 rng(seed);
    truth_ = iktest::frontalPose(model_, rng);
    prior_ = iktest::perturb(model_, truth_, rng);
    observed_.render(rasterizer_, model_, camera_, truth_);
    predicted_.render(rasterizer_, model_, camera_, prior_);
  }
  CorrespondenceBuilder builder(const CorrespondenceConfig& config = {}) {
    Result<CorrespondenceBuilder> b = CorrespondenceBuilder::create(model_.mesh(), camera_, config);
    EXPECT_TRUE(b.isOk()) << b.message();
    return std::move(b.value());
  }
  ImageRegion whole() const { return ImageRegion::whole(camera_.width, camera_.height); }

  HandModel model_;
  CameraIntrinsics camera_;
  Rasterizer rasterizer_;
  RenderMaps observed_, predicted_;
  HandPose truth_, prior_;
};

TEST_F(IkCorrespondences, OneConstraintPerSharedPatchOnAVisibleVertexOfThatPatch) {
  renderScene(41);
  CorrespondenceBuilder b = builder();
  IkConstraintSet set;
  ASSERT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), whole(), set),
            CorrespondenceStatus::kOk);
  EXPECT_GE(set.count, 10);  // the palm side shows the ten finger patches and five palm patches
  std::array<Vec2f, kPatchCount> seen{}, rendered{};
  std::array<std::uint32_t, kPatchCount> seenCount{}, renderedCount{};
  computeIdCentroids(observed_.ids.view(), kPatchCount, seen, seenCount);
  computeIdCentroids(predicted_.ids.view(), kPatchCount, rendered, renderedCount);
  std::set<int> patches;
  const Mesh& mesh = model_.mesh();
  for (const IkConstraint& c : set.view()) {
    const auto i = static_cast<std::size_t>(c.patch - 1);
    EXPECT_TRUE(patches.insert(c.patch).second) << "patch " << int(c.patch) << " twice";
    EXPECT_GE(seenCount[i], 8u);
    EXPECT_GE(renderedCount[i], 8u);
    EXPECT_LT((c.observed - seen[i]).norm(), 1e-3f);
    EXPECT_LT((c.predicted - rendered[i]).norm(), 1e-3f);
    EXPECT_GT(c.weight, 0.0f);
    EXPECT_LT(c.weight, 1.0f);
    const Vec2d vertexPx = camera_.project(predicted_.posed.vertices[static_cast<std::size_t>(c.vertex)].cast<double>());
    EXPECT_LT((c.offset - (vertexPx.cast<float>() - c.predicted)).norm(), 1e-3f);
    // The vertex belongs to a triangle of the patch that won pixels in the predicted render.
    bool onVisibleTriangle = false;
    for (int y = 0; y < camera_.height && !onVisibleTriangle; ++y) {
      for (int x = 0; x < camera_.width && !onVisibleTriangle; ++x) {
        const std::int32_t t = predicted_.triangles.at(x, y);
        if (t < 0 || mesh.trianglePatch[static_cast<std::size_t>(t)] != c.patch) continue;
        for (const std::uint32_t v : mesh.triangles[static_cast<std::size_t>(t)])
          onVisibleTriangle = onVisibleTriangle || static_cast<int>(v) == c.vertex;
      }
    }
    EXPECT_TRUE(onVisibleTriangle) << "patch " << int(c.patch);
    // ... and is not hidden: the depth buffer at its pixel is not nearer than it.
    const Vec3f& p = predicted_.posed.vertices[static_cast<std::size_t>(c.vertex)];
    const Vec2d px = camera_.project(p.cast<double>());
    const float depth = predicted_.depth.at(static_cast<int>(std::lround(px.x())),
                                            static_cast<int>(std::lround(px.y())));
    EXPECT_LE(p.z(), depth + b.config().depthToleranceMm) << "patch " << int(c.patch);
    // The nearest such vertex: a few pixels from the predicted centroid at most.
    EXPECT_LT((px.cast<float>() - c.predicted).norm(), 6.0f) << "patch " << int(c.patch);
  }
}

// Three rounds of the tracker's loop on rendered maps, with §4.3's constraints (offset 0) and
// with the vertex offset kept.
TEST_F(IkCorrespondences, RenderedConstraintsMoveThePoseTowardTheTruth) {
  for (const bool keepOffset : {false, true}) {
    CorrespondenceConfig config;
    config.keepVertexOffset = keepOffset;
    CorrespondenceBuilder b = builder(config);
    Result<IkSolver> solver = IkSolver::create(model_, camera_, defaultIkCovariances());
    ASSERT_TRUE(solver.isOk()) << solver.message();
    double before = 0.0, once = 0.0, thrice = 0.0;
    constexpr int kScenes = 6;
    for (int scene = 0; scene < kScenes; ++scene) {
      renderScene(100u + static_cast<std::uint32_t>(scene));
      HandPose q = prior_;
      before += iktest::jointErrorMm(model_, prior_, truth_);
      // Three rounds of render the estimate, correspond, solve; the prior stays q_p.
      for (int round = 0; round < 3; ++round) {
        if (round > 0) predicted_.render(rasterizer_, model_, camera_, q);
        IkConstraintSet set;
        ASSERT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), whole(), set),
                  CorrespondenceStatus::kOk);
        IkProblem p;
        p.prior = prior_;
        p.start = q;
        p.constraints = set.view();
        const IkResult r = solver->solve(p);
        ASSERT_EQ(r.status, IkStatus::kOk);
        EXPECT_LT(r.finalRmsPx, r.initialRmsPx);
        q = r.pose;
        if (round == 0) once += iktest::jointErrorMm(model_, q, truth_);
      }
      thrice += iktest::jointErrorMm(model_, q, truth_);
    }
    std::printf("rendered correspondences, vertex offset %s: joint error %.2f mm -> %.2f (one "
                "solve) -> %.2f (three)\n",
                keepOffset ? "kept" : "0 (§4.3)", before / kScenes, once / kScenes, thrice / kScenes);
    EXPECT_LT(once, (keepOffset ? 0.3 : 0.45) * before);
    EXPECT_LT(thrice, (keepOffset ? 0.25 : 0.35) * before);
  }
}

TEST_F(IkCorrespondences, OnlyPixelsInsideTheRegionCount) {
  renderScene(43);
  CorrespondenceBuilder b = builder();
  IkConstraintSet set;
  // The left half of the hand's bounding box.
  int x0 = camera_.width, x1 = 0, y0 = camera_.height, y1 = 0;
  for (int y = 0; y < camera_.height; ++y)
    for (int x = 0; x < camera_.width; ++x)
      if (observed_.ids.at(x, y) != kBackground)
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  const ImageRegion half{x0 - 2, y0 - 2, (x0 + x1) / 2, y1 + 3};
  ASSERT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), half, set),
            CorrespondenceStatus::kOk);
  ASSERT_GT(set.count, 0);
  std::array<Vec2f, kPatchCount> seen{};
  std::array<std::uint32_t, kPatchCount> count{};
  computeIdCentroids(subView(observed_.ids.view(), half), kPatchCount, seen, count);
  for (const IkConstraint& c : set.view()) {
    const auto i = static_cast<std::size_t>(c.patch - 1);
    EXPECT_LT((c.observed - (seen[i] + Vec2f(float(half.x0), float(half.y0)))).norm(), 1e-3f);
    EXPECT_LT(c.observed.x(), static_cast<float>(half.x1));
    const Vec2d px = camera_.project(predicted_.posed.vertices[static_cast<std::size_t>(c.vertex)].cast<double>());
    EXPECT_TRUE(half.contains(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y()))));
  }
  IkConstraintSet whole;
  ASSERT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), this->whole(), whole),
            CorrespondenceStatus::kOk);
  EXPECT_LT(set.count, whole.count);
  // An empty region or one off the frame: nothing, and no error.
  EXPECT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), ImageRegion{}, set),
            CorrespondenceStatus::kOk);
  EXPECT_EQ(set.count, 0);
  EXPECT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), ImageRegion{700, 0, 900, 100}, set),
            CorrespondenceStatus::kOk);
  EXPECT_EQ(set.count, 0);
}

TEST_F(IkCorrespondences, SmallPatchesGiveNoConstraint) {
  renderScene(45);
  CorrespondenceConfig config;
  config.minPixels = 1 << 20;
  CorrespondenceBuilder b = builder(config);
  IkConstraintSet set;
  ASSERT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), whole(), set),
            CorrespondenceStatus::kOk);
  EXPECT_EQ(set.count, 0);
}

TEST_F(IkCorrespondences, RejectsMismatchedInput) {
  renderScene(47);
  CorrespondenceBuilder b = builder();
  IkConstraintSet set;
  PredictedRender bad = predicted_.predicted();
  bad.depth = {};
  EXPECT_EQ(b.build(bad, observed_.ids.view(), whole(), set), CorrespondenceStatus::kBadView);
  Image<std::uint8_t> small(320, 240);
  EXPECT_EQ(b.build(predicted_.predicted(), small.view(), whole(), set),
            CorrespondenceStatus::kBadView);
  PosedMesh shortMesh;
  shortMesh.vertices.resize(3);
  bad = predicted_.predicted();
  bad.posed = &shortMesh;
  EXPECT_EQ(b.build(bad, observed_.ids.view(), whole(), set), CorrespondenceStatus::kMeshMismatch);
  CorrespondenceConfig config;
  config.halfWeightPixels = 0.0f;
  Result<CorrespondenceBuilder> r = CorrespondenceBuilder::create(model_.mesh(), camera_, config);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find("ik.half_weight_pixels"), std::string::npos);
  config = {};
  config.areaRatioPower = -1.0f;
  r = CorrespondenceBuilder::create(model_.mesh(), camera_, config);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.message().find("ik.area_ratio_power"), std::string::npos);
}

// A patch seen as a sliver of its predicted area (most of it hidden, as a curled finger's in a
// fist) pulls with the area ratio's share of its weight; the others keep theirs times their own
// ratio, and with the power 0 (off) every weight is m / (m + halfWeightPixels).
TEST_F(IkCorrespondences, ASliverOfAPatchPullsWithItsAreaRatio) {
  renderScene(41);
  // Keep only every tenth row of the largest observed patch: a tenth of its pixels, its
  // centroid about where it was.
  std::array<Vec2f, kPatchCount> centroid{};
  std::array<std::uint32_t, kPatchCount> seen{}, rendered{};
  computeIdCentroids(predicted_.ids.view(), kPatchCount, centroid, rendered);
  computeIdCentroids(observed_.ids.view(), kPatchCount, centroid, seen);
  const auto largest = static_cast<std::size_t>(std::max_element(seen.begin(), seen.end()) - seen.begin());
  const auto sliver = static_cast<std::uint8_t>(largest + 1);
  for (int y = 0; y < camera_.height; ++y)
    for (int x = 0; x < camera_.width; ++x)
      if (observed_.ids.at(x, y) == sliver && y % 10 != 0) observed_.ids.at(x, y) = kBackground;
  computeIdCentroids(observed_.ids.view(), kPatchCount, centroid, seen);
  ASSERT_LT(seen[largest] * 5, rendered[largest]);

  IkConstraintSet off, on, squared;
  ASSERT_EQ(builder().build(predicted_.predicted(), observed_.ids.view(), whole(), off), CorrespondenceStatus::kOk);
  CorrespondenceConfig config;
  config.areaRatioPower = 1.0f;
  ASSERT_EQ(builder(config).build(predicted_.predicted(), observed_.ids.view(), whole(), on), CorrespondenceStatus::kOk);
  config.areaRatioPower = 2.0f;
  ASSERT_EQ(builder(config).build(predicted_.predicted(), observed_.ids.view(), whole(), squared), CorrespondenceStatus::kOk);
  ASSERT_EQ(off.count, on.count);
  ASSERT_EQ(off.count, squared.count);
  bool sawSliver = false;
  for (int k = 0; k < off.count; ++k) {
    const IkConstraint &a = off.items[static_cast<std::size_t>(k)], &b = on.items[static_cast<std::size_t>(k)];
    ASSERT_EQ(a.patch, b.patch);
    EXPECT_EQ(a.vertex, b.vertex);  // the pairing is the same; only the weight changes
    const auto i = static_cast<std::size_t>(a.patch - 1);
    const float m = static_cast<float>(std::min(seen[i], rendered[i]));
    const float ratio = m / static_cast<float>(std::max(seen[i], rendered[i]));
    EXPECT_FLOAT_EQ(a.weight, m / (m + 40.0f));
    EXPECT_NEAR(b.weight, a.weight * ratio, 1e-6f);
    EXPECT_NEAR(squared.items[static_cast<std::size_t>(k)].weight, a.weight * ratio * ratio, 1e-6f);
    if (a.patch == sliver) {
      sawSliver = true;
      EXPECT_LT(b.weight, 0.2f * a.weight);
    }
  }
  EXPECT_TRUE(sawSliver);
}

// Patch shape: an elongated patch's weight is split between its centroid (1 - s) and its four
// axis ends (s / 4 each), the ends are the two maps' ellipses paired end for end, and each end
// is paired with the visible vertex of its patch nearest the predicted end.
TEST_F(IkCorrespondences, ShapePointsSplitAPatchsWeightOverItsAxisEnds) {
  renderScene(41);
  IkConstraintSet off, on;
  ASSERT_EQ(builder().build(predicted_.predicted(), observed_.ids.view(), whole(), off), CorrespondenceStatus::kOk);
  CorrespondenceConfig config;
  config.shapeWeight = 0.5f;
  ASSERT_EQ(builder(config).build(predicted_.predicted(), observed_.ids.view(), whole(), on), CorrespondenceStatus::kOk);
  std::array<PatchEllipse, kPatchCount> seen{}, rendered{};
  computePatchEllipses(observed_.ids.view(), whole(), seen);
  computePatchEllipses(predicted_.ids.view(), whole(), rendered);
  std::array<float, kPatchCount + 1> offWeight{}, onWeight{};
  std::array<int, kPatchCount + 1> ends{};
  for (const IkConstraint& c : off.view()) offWeight[c.patch] = c.weight;
  for (const IkConstraint& c : on.view()) {
    onWeight[c.patch] += c.weight;
    const Vec2d px = camera_.project(predicted_.posed.vertices[static_cast<std::size_t>(c.vertex)].cast<double>());
    EXPECT_LT((c.offset - (px.cast<float>() - c.predicted)).norm(), 1e-3f);
    if (c.point == 0) continue;
    ++ends[c.patch];
    const auto i = static_cast<std::size_t>(c.patch - 1);
    const std::size_t k = c.point - 1u;
    EXPECT_LT((c.observed - axisEnds(seen[i], rendered[i])[k]).norm(), 1e-3f);
    EXPECT_LT((c.predicted - axisEnds(rendered[i], rendered[i])[k]).norm(), 1e-3f);
    EXPECT_LE(std::max(seen[i].roundness(), rendered[i].roundness()), config.shapeMaxRoundness);
    EXPECT_GE(std::min(seen[i].count, rendered[i].count), 40u);
  }
  int shaped = 0;
  for (int p = 1; p <= kPatchCount; ++p) {
    const auto pi = static_cast<std::size_t>(p);
    EXPECT_NEAR(onWeight[pi], offWeight[pi], 1e-5f) << "patch " << p;  // the same total pull
    EXPECT_TRUE(ends[pi] == 0 || ends[pi] == 4) << "patch " << p;
    shaped += ends[pi] == 4 ? 1 : 0;
  }
  EXPECT_GE(shaped, 5);  // the palm side shows several elongated patches
  EXPECT_EQ(on.count, off.count + 4 * shaped);
  // At s = 1 the ends carry the whole weight and the shaped patches lose their centroid.
  config.shapeWeight = 1.0f;
  IkConstraintSet ends1;
  ASSERT_EQ(builder(config).build(predicted_.predicted(), observed_.ids.view(), whole(), ends1), CorrespondenceStatus::kOk);
  EXPECT_EQ(ends1.count, off.count + 3 * shaped);
  config.shapeWeight = 1.5f;
  Result<CorrespondenceBuilder> bad = CorrespondenceBuilder::create(model_.mesh(), camera_, config);
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.message().find("ik.shape_weight"), std::string::npos);
}

// A prior off the truth in rotation only (15° about a random axis; fingers and wrist position
// right), default covariances: three rounds of render, correspond, solve, with centroids alone
// and with the patches' shape at the tracker's weight (s = 1: the elongated patches pull
// through their axis ends). The ends see the turn of a patch that its centroid does not.
// Measured on x86-64 (12 scenes): rotation 15° -> 4.42° with centroids, 4.18° with the shape
// (0.95x), joint error 5.70 -> 5.43 mm (0.95x); the bounds (0.98x) leave a margin for other
// architectures' renders (docs/IK.md, "Known issue"). A small gain: the prior's pull dominates.
TEST_F(IkCorrespondences, ShapeConstraintsRecoverARotatedPriorBetterThanCentroids) {
  Result<IkSolver> solver = IkSolver::create(model_, camera_, defaultIkCovariances());
  ASSERT_TRUE(solver.isOk()) << solver.message();
  constexpr int kScenes = 12;
  std::array<double, 2> rotationDeg{}, jointMm{};
  for (int scene = 0; scene < kScenes; ++scene) {
    std::mt19937 rng(300u + static_cast<std::uint32_t>(scene));
    truth_ = iktest::frontalPose(model_, rng);
    prior_ = truth_;
    std::normal_distribution<float> n(0.0f, 1.0f);
    const Vec3f axis = Vec3f(n(rng), n(rng), n(rng)).normalized();
    setPoseRotation(prior_, Eigen::Quaternionf(Eigen::AngleAxisf(15.0f * iktest::kDeg, axis)) *
                                poseRotation(truth_));
    observed_.render(rasterizer_, model_, camera_, truth_);
    for (std::size_t withShape = 0; withShape < 2; ++withShape) {
      CorrespondenceConfig config;
      config.shapeWeight = withShape ? 1.0f : 0.0f;
      CorrespondenceBuilder b = builder(config);
      HandPose q = prior_;
      for (int round = 0; round < 3; ++round) {
        predicted_.render(rasterizer_, model_, camera_, q);
        IkConstraintSet set;
        ASSERT_EQ(b.build(predicted_.predicted(), observed_.ids.view(), whole(), set),
                  CorrespondenceStatus::kOk);
        IkProblem p;
        p.prior = prior_;
        p.start = q;
        p.constraints = set.view();
        const IkResult r = solver->solve(p);
        ASSERT_EQ(r.status, IkStatus::kOk);
        q = r.pose;
      }
      rotationDeg[withShape] += poseRotation(q).angularDistance(poseRotation(truth_)) / iktest::kDeg;
      jointMm[withShape] += iktest::jointErrorMm(model_, q, truth_);
    }
  }
  std::printf("prior 15 deg off: centroids %.2f deg, %.2f mm; with shape (s = 1) %.2f deg, %.2f mm\n",
              rotationDeg[0] / kScenes, jointMm[0] / kScenes, rotationDeg[1] / kScenes,
              jointMm[1] / kScenes);
  EXPECT_LT(rotationDeg[1], 0.98 * rotationDeg[0]);
  EXPECT_LT(jointMm[1], 0.98 * jointMm[0]);
}

}  // namespace
}  // namespace chromocap
