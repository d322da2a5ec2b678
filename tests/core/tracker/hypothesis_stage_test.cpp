// HypothesisStage (hypothesis_stage.h): the final pose that explains the classified colours
// replaces the lookup's by more than the margin, the right blend is kept, the neighbours'
// second rotation group and its share of the weights are found, q_h moves with the crop, the
// best fit's maps are copied whole, and nothing allocates.
#include "tracker/hypothesis_stage.h"

#include "../database/database_test_support.h"

#include "chromocap/pose_math.h"
#include "tracker/pose_render.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "rendered_pose.h"

#include <cstdio>
#include <numbers>
#include <random>

namespace chromocap::tracking {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
constexpr ImageRegion kRegion{160, 80, 480, 400};

// A hand 450 mm away, fingers between open and a loose fist, turned up to 40° about a random
// axis; its rendering's colours stand for the classified frame.
struct Scene {
  HandModel model = HandModel::create();
  CameraIntrinsics camera;
  Garment garment = defaultGlove();
  Image<std::uint8_t> colours{camera.width, camera.height};
  PoseRender render{model, camera};

  HandPose truth(std::mt19937& rng) const { return testing::randomHandPose(model, rng, 0.1f, 0.5f); }
  void observe(const HandPose& q) { testing::renderColours(model, camera, garment, q, colours); }
  // q turned by `deg` about a random axis through its posed mesh's centroid (where the crop
  // puts the hand), as a wrong prior's rotation is.
  HandPose turned(const HandPose& q, float deg, std::mt19937& rng) const {
    return testing::turnedAboutCentroid(model, q, deg, rng);
  }
  int score(const HypothesisStage& stage, const HandPose& q, int& glove) {
    render.render(q, kRegion, RenderMaps::kPatchIds);
    return stage.agreement(render.patchIds(), colours.view(), kRegion, glove);
  }
};

TEST(HypothesisStage, TheRightHypothesisReplacesABlendTurned30Degrees) {
  Scene s;
  const HypothesisStage stage(s.model, s.camera, s.garment, HypothesisConfig{});
  std::mt19937 rng(3);
  for (int i = 0; i < 6; ++i) {
    const HandPose truth = s.truth(rng);
    s.observe(truth);
    const HandPose wrong = s.turned(truth, 30.0f, rng);
    const HandPose right = s.turned(truth, 3.0f, rng);  // a fit is never exact
    int glove = 0;
    const int kept = s.score(stage, wrong, glove);
    const int candidate = s.score(stage, right, glove);
    std::printf("scene %d: blend 30 deg off %d, hypothesis 3 deg off %d, of %d glove pixels\n", i, kept,
                candidate, glove);
    EXPECT_GT(glove, 1000);
    EXPECT_TRUE(stage.replaces(candidate, kept, glove)) << "scene " << i;
  }
}

// At margin 0.05 (session 9's default) a blend 0.5° off is kept against the exact truth in
// every scene; at today's 0.03 the truth replaces it in scene 4 (4.4% of the glove pixels
// better), which the next test counts.
TEST(HypothesisStage, KeepsABlendThatIsRight) {
  Scene s;
  HypothesisConfig config;
  config.margin = 0.05f;
  const HypothesisStage stage(s.model, s.camera, s.garment, config);
  std::mt19937 rng(5);
  for (int i = 0; i < 6; ++i) {
    const HandPose truth = s.truth(rng);
    s.observe(truth);
    int glove = 0;
    const int kept = s.score(stage, s.turned(truth, 0.5f, rng), glove);
    // A hypothesis 30° off loses; the exact truth scores higher than the blend 0.5° off but
    // within the margin, so the blend is kept (no switch on a fit's noise).
    EXPECT_FALSE(stage.replaces(s.score(stage, s.turned(truth, 30.0f, rng), glove), kept, glove)) << "scene " << i;
    const int exact = s.score(stage, truth, glove);
    std::printf("scene %d: exact %d, 0.5 deg off %d, of %d glove pixels\n", i, exact, kept, glove);
    EXPECT_GE(exact, kept) << "scene " << i;
    EXPECT_FALSE(stage.replaces(exact, kept, glove)) << "scene " << i << ": " << exact << " vs " << kept;
    // With no margin the exact truth replaces it.
    HypothesisConfig noMargin;
    noMargin.margin = 0.0f;
    EXPECT_EQ(HypothesisStage(s.model, s.camera, s.garment, noMargin).replaces(exact, kept, glove), exact > kept);
  }
}

// The default margin (0.03) never takes a pose 30° off over a blend 0.5° off, and the exact
// truth replaces that blend exactly when it agrees with more than 3% of the glove pixels more.
// (How many of the six scenes switch is not asserted: the truth's lead over a blend 0.5° off
// is 2.3-4.0% of the glove pixels on these renders, on both sides of the margin, and the
// renders differ by a few pixels between x86-64 and aarch64.)
TEST(HypothesisStage, TheDefaultMarginSwitchesOnlyOnAClearlyBetterFit) {
  Scene s;
  const HypothesisConfig defaults;
  const HypothesisStage stage(s.model, s.camera, s.garment, defaults);
  std::mt19937 rng(5);
  for (int i = 0; i < 6; ++i) {
    const HandPose truth = s.truth(rng);
    s.observe(truth);
    int glove = 0;
    const int kept = s.score(stage, s.turned(truth, 0.5f, rng), glove);
    const int wrong = s.score(stage, s.turned(truth, 30.0f, rng), glove);
    EXPECT_FALSE(stage.replaces(wrong, kept, glove)) << "scene " << i;
    const int exact = s.score(stage, truth, glove);
    std::printf("scene %d: exact %d, 0.5 deg off %d, 30 deg off %d, of %d glove pixels\n", i, exact, kept, wrong,
                glove);
    EXPECT_EQ(stage.replaces(exact, kept, glove),
              static_cast<float>(exact - kept) > defaults.margin * static_cast<float>(glove))
        << "scene " << i;
  }
}

// Rendered against background only, a pose covering more pixels scores lower: every glove
// pixel over background is a disagreement, and background on both sides counts nothing.
TEST(HypothesisStage, AgreementCountsAgreeingMinusDisagreeingPixels) {
  Scene s;
  const HypothesisStage stage(s.model, s.camera, s.garment, HypothesisConfig{});
  s.colours.fill(kBackground);
  int glove = -1;
  HandPose q = HandModel::neutralPose();
  q[dof::kTz] = 450.0f;
  const int rendered = s.render.render(q, kRegion, RenderMaps::kPatchIds);
  EXPECT_EQ(stage.agreement(s.render.patchIds(), s.colours.view(), kRegion, glove), -rendered);
  EXPECT_EQ(glove, 0);
  s.observe(q);
  EXPECT_EQ(stage.agreement(s.render.patchIds(), s.colours.view(), kRegion, glove), rendered);
  EXPECT_EQ(glove, rendered);
}

// Five neighbours in two rotation groups 40° apart, interleaved in rank: the group the best
// one is not in is found, best first; neighbours within 10° of each other do not split.
TEST(HypothesisStage, FindsTheNeighboursOtherRotationGroup) {
  std::mt19937 rng(29);
  Scene s;
  const HandPose base = s.truth(rng);
  const HandPose other = s.turned(base, 40.0f, rng);
  DatabaseWriter w(testing::testMetadata());
  const std::array<int, 5> group{0, 1, 0, 1, 1};
  for (std::uint32_t i = 0; i < 5; ++i) {
    DatabaseEntry e = testing::syntheticEntry(i);
    e.pose = s.turned(group[i] == 0 ? base : other, 4.0f, rng);
    e.pose.segment<3>(dof::kTx).setZero();
    ASSERT_TRUE(w.add(e).isOk());
  }
  const testing::OpenedDatabase db = testing::openBytes(testing::serialised(w));
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  const std::array<Neighbour, 5> neighbours{{{0, 10}, {1, 11}, {2, 12}, {3, 13}, {4, 14}}};
  std::array<Neighbour, kMaxNeighbours> out{};
  const std::array<float, 5> weights{0.4f, 0.1f, 0.3f, 0.1f, 0.1f};
  const long before = testing::allocationCount();
  const RotationGroup g = otherRotationGroup(db.view.value(), neighbours, 20.0f * kDeg, out, weights);
  EXPECT_EQ(testing::allocationCount() - before, 0);
  ASSERT_EQ(g.count, 3u);
  EXPECT_EQ(out[0].index, 1u);
  EXPECT_EQ(out[1].index, 3u);
  EXPECT_EQ(out[2].index, 4u);
  EXPECT_NEAR(g.weightShare, 0.3f, 1e-6f);  // entries 1, 3 and 4 of the Eq. 4.1 weights
  EXPECT_EQ(otherRotationGroup(db.view.value(), neighbours, 20.0f * kDeg, out).weightShare, 0.0f);
  EXPECT_EQ(otherRotationGroup(db.view.value(), neighbours, 60.0f * kDeg, out).count, 0u);
  EXPECT_EQ(otherRotationGroup(db.view.value(), std::span(neighbours).first(1), 20.0f * kDeg, out).count, 0u);
  // prepare() fits the group only when its share is above clusterShare.
  HypothesisConfig config;
  config.otherCluster = true;
  const Crop crop{320.0f, 240.0f, 60.0f};
  for (const float share : {0.0f, 0.25f, 0.35f}) {
    config.clusterShare = share;
    HypothesisStage stage(s.model, s.camera, s.garment, config);
    const long preparing = testing::allocationCount();
    const int n = stage.prepare(db.view.value(), neighbours, weights, crop, 500.0f, 1.0f, std::nullopt, base, base);
    EXPECT_EQ(testing::allocationCount() - preparing, 0);
    EXPECT_EQ(n, share < 0.3f ? 1 : 0) << "share " << share;
    if (n == 1) {
      EXPECT_EQ(stage.source(0), HypothesisSource::kOtherCluster);
    }
  }
}

// keepRefined(): the copy of a fit's maps holds the region's patches (background outside it,
// an earlier frame's region cleared) and its region-sized colours, without allocating.
TEST(HypothesisStage, KeepsACopyOfTheBestFitsMaps) {
  Scene s;
  HypothesisStage stage(s.model, s.camera, s.garment, HypothesisConfig{});
  Image<std::uint8_t> patches(s.camera.width, s.camera.height, 7);
  Image<std::uint8_t> colours(s.camera.width, s.camera.height, 3);
  const ImageRegion first{100, 50, 300, 250}, second{200, 150, 260, 210};
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) patches.at(x, y) = static_cast<std::uint8_t>((x + y) % 23);
  stage.keepRefined(patches.view(), subView(colours.view(), first), first);
  colours.fill(5);
  const long before = testing::allocationCount();
  stage.keepRefined(patches.view(), subView(ConstIdImageView(colours.view()), second), second);
  EXPECT_EQ(testing::allocationCount() - before, 0);
  const ConstIdImageView kept = stage.keptPatches();
  int wrong = 0;
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const bool inside = x >= second.x0 && x < second.x1 && y >= second.y0 && y < second.y1;
      wrong += kept.at(x, y) != (inside ? patches.at(x, y) : kBackground);
    }
  EXPECT_EQ(wrong, 0);
  const ConstIdImageView c = stage.keptColours();
  ASSERT_EQ(c.width, second.width());
  ASSERT_EQ(c.height, second.height());
  int other = 0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) other += c.at(x, y) != 5;
  EXPECT_EQ(other, 0);
}

// prepare(): the sources in order, q_h moved as the crop moved, the search's answer only when
// it is not the blend itself, and no allocation.
TEST(HypothesisStage, PreparesThePreviousPoseAtThisCropAndTheSearchsAnswer) {
  Scene s;
  HypothesisConfig config;
  config.previous = true;
  config.rotationSearch = true;
  HypothesisStage stage(s.model, s.camera, s.garment, config);
  std::mt19937 rng(31);
  const HandPose previous = s.truth(rng);
  const HandPose blended = s.turned(previous, 10.0f, rng);
  const HandPose searched = s.turned(blended, 5.0f, rng);
  const testing::OpenedDatabase db = testing::openBytes(testing::serialised(testing::syntheticWriter(2)));
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  const DatabaseView& none = db.view.value();  // unused without config.otherCluster
  stage.remember(Crop{300.0f, 200.0f, 60.0f});
  const Crop crop{312.0f, 195.0f, 62.0f};
  const long before = testing::allocationCount();
  ASSERT_EQ(stage.prepare(none, {}, {}, crop, 500.0f, 1.0f, previous, blended, searched), 2);
  EXPECT_EQ(testing::allocationCount() - before, 0);
  EXPECT_EQ(stage.source(0), HypothesisSource::kPrevious);
  EXPECT_EQ(stage.source(1), HypothesisSource::kRotationSearch);
  EXPECT_EQ(stage.hypothesis(1), searched);
  const HandPose& moved = stage.hypothesis(0);
  EXPECT_EQ(moved.segment<23>(3), previous.segment<23>(3));  // rotation and fingers are q_h's
  const Vec2d from = s.camera.project(previous.segment<3>(dof::kTx).cast<double>());
  const Vec2d to = s.camera.project(moved.segment<3>(dof::kTx).cast<double>());
  EXPECT_NEAR(to.x() - from.x(), 12.0, 1e-3);
  EXPECT_NEAR(to.y() - from.y(), -5.0, 1e-3);
  EXPECT_NEAR(moved[dof::kTz], previous[dof::kTz], 1e-3f);
  // No q_h (after a loss), and a search that kept the blend: nothing but (a).
  EXPECT_EQ(stage.prepare(none, {}, {}, crop, 500.0f, 1.0f, std::nullopt, blended, blended), 0);
}

}  // namespace
}  // namespace chromocap::tracking
