// RotationSearch (§4.3 / §5.3.4, rotation_search.h): among turns of the prior, the one whose
// rendering matches the classified colours best is the answer, and the search allocates nothing.
#include "tracker/rotation_search.h"

#include "../database/database_test_support.h"

#include "chromocap/patch_layout.h"
#include "chromocap/pose_math.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "rendered_pose.h"

#include <cstdio>
#include <numbers>
#include <random>
#include <string>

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

  HandPose truth(std::mt19937& rng) const { return testing::randomHandPose(model, rng, 0.3f, 0.4f); }
  // q with other finger angles: 0.1..0.9 of each range, drawn afresh (the lookup's fingers
  // are often this wrong in a fist; docs/RESULTS.md "Where the residual is").
  HandPose otherFingers(const HandPose& q, std::mt19937& rng) const {
    std::uniform_real_distribution<float> u(0.1f, 0.9f);
    HandPose out = q;
    for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const float a = u(rng);
      out[i] = (1.0f - a) * model.lowerLimits()[k] + a * model.upperLimits()[k];
    }
    return model.clampToLimits(out);
  }
  // The classified colours of a frame showing `q`: its rendering, patch ids mapped to colours.
  void observe(const HandPose& q) { testing::renderColours(model, camera, garment, q, colours); }
  // The prior: the truth turned by `deg` about a random axis through the posed mesh's
  // centroid (the crop places the hand where it is seen, so what the prior gets wrong is the
  // turn about what is seen, not the wrist's place).
  HandPose turned(const HandPose& q, float deg, std::mt19937& rng) const {
    return testing::turnedAboutCentroid(model, q, deg, rng);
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
  EXPECT_LT(after, 0.85f * before) << "mean rotation error " << before << " -> " << after << " deg";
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

TEST(RotationSearch, RotationPatchesAreThePalmBonesPatches) {
  // Derived from the mesh's skinning: the glove's ten palm-slab patches, no finger patch (the
  // thumb's proximal patch covers the metacarpal, which moves with the thumb's angles).
  const std::array<bool, kPatchCount + 1> r = rotationPatches(HandModel::create().mesh());
  EXPECT_FALSE(r[0]);
  for (int p = 1; p <= kPatchCount; ++p)
    EXPECT_EQ(r[static_cast<std::size_t>(p)], patch::isBackOfHand(p) || patch::isPalmSide(p)) << "patch " << p;
}

// The prior's rotation 15° off *and* its fingers wrong: the rotation-patch score still turns
// it toward the observed rotation; the all-colour score is printed beside it for comparison.
// How far it gets depends on the last bits of the rasterization (which pixel an edge falls on
// decides between candidates): mean 15 -> 8.0° on x86-64, 15 -> 11.3° on aarch64 and armhf
// (under qemu-user), so the bound is that it turns toward the truth on average by a margin
// both reach, and never to a worse score; docs/RESULTS.md issue 8, session 8.
TEST(RotationSearch, RotationPatchScoreFindsTheRotationUnderWrongFingers) {
  Scene s;
  RotationSearchConfig config{12.0f, 2, 2};
  config.score = RotationScore::kRotationPatches;
  RotationSearch palm(s.model, s.camera, s.garment, config);
  RotationSearch colours(s.model, s.camera, s.garment, {12.0f, 2, 2});
  std::mt19937 rng(19);
  float before = 0.0f, after = 0.0f, afterColours = 0.0f;
  constexpr int kScenes = 8;
  for (int i = 0; i < kScenes; ++i) {
    const HandPose truth = s.truth(rng);
    s.observe(truth);
    const HandPose prior = s.otherFingers(s.turned(truth, 15.0f, rng), rng);
    const HandPose& best = palm.search(prior, std::nullopt, s.colours.view(), kRegion);
    const float e = rotationErrorDeg(best, truth);
    const float eC = rotationErrorDeg(colours.search(prior, std::nullopt, s.colours.view(), kRegion), truth);
    std::printf("scene %d: %.1f -> %.1f deg (all colours %.1f), candidate %d\n", i, rotationErrorDeg(prior, truth), e,
                eC, palm.bestCandidate());
    EXPECT_LE(palm.bestCost(), palm.priorCost());
    EXPECT_EQ(best.segment<20>(dof::kFirstFinger), prior.segment<20>(dof::kFirstFinger));
    before += rotationErrorDeg(prior, truth);
    after += e;
    afterColours += eC;
  }
  before /= kScenes;
  after /= kScenes;
  std::printf("mean %.1f -> %.1f deg (all colours %.1f)\n", before, after, afterColours / kScenes);
  EXPECT_LT(after, 0.85f * before) << "mean rotation error " << before << " -> " << after << " deg";
}

// A three-entry database whose second entry has the observed rotation: with the neighbours'
// rotations as candidates (and no axis steps) the search takes it, and with only the first
// neighbour allowed it cannot.
TEST(RotationSearch, TakesTheNeighbourWhoseRotationIsSeen) {
  Scene s;
  std::mt19937 rng(23);
  const HandPose truth = s.truth(rng);
  s.observe(truth);
  const HandPose prior = s.turned(truth, 20.0f, rng);
  DatabaseWriter w(testing::testMetadata());
  for (std::uint32_t i = 0; i < 3; ++i) {
    DatabaseEntry e = testing::syntheticEntry(i);
    e.pose = i == 1 ? truth : s.turned(truth, 30.0f, rng);
    e.pose.segment<3>(dof::kTx).setZero();
    ASSERT_TRUE(w.add(e).isOk());
  }
  const testing::OpenedDatabase db = testing::openBytes(testing::serialised(w));
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  const std::array<Neighbour, 3> neighbours{{{0, 10}, {1, 20}, {2, 30}}};
  HandPose blend = prior;  // placed on the optical axis: the camera's rotation is the blend's
  blend.segment<3>(dof::kTx).setZero();

  RotationSearchConfig config{0.0f, 2, 2};
  config.neighbourCandidates = 3;
  config.score = RotationScore::kRotationPatches;
  ASSERT_TRUE(config.enabled());
  RotationSearch search(s.model, s.camera, s.garment, config);
  search.setNeighbours(*db.view, neighbours, blend, prior);
  const HandPose& best = search.search(prior, std::nullopt, s.colours.view(), kRegion);
  EXPECT_EQ(search.bestCandidate(), 3);  // 0 q_p, 1 q_h (none), 2..4 the neighbours
  EXPECT_LT(rotationErrorDeg(best, truth), 0.5f);

  config.neighbourCandidates = 1;
  RotationSearch first(s.model, s.camera, s.garment, config);
  first.setNeighbours(*db.view, neighbours, blend, prior);
  EXPECT_GT(rotationErrorDeg(first.search(prior, std::nullopt, s.colours.view(), kRegion), truth), 5.0f);
  EXPECT_NE(first.bestCandidate(), 3);
}

// searchBelowPatches: the rule that the IK's palm centroids pin the rotation when enough
// rotation patches are in view.
TEST(RotationSearch, SkipsTheSearchWhenEnoughPalmPatchesAreVisible) {
  Scene s;
  std::mt19937 rng(5);
  const HandPose truth = s.truth(rng);
  s.observe(truth);
  const HandPose prior = s.turned(truth, 15.0f, rng);
  RotationSearchConfig config{12.0f, 2, 2};
  RotationSearch always(s.model, s.camera, s.garment, config);
  (void)always.search(prior, std::nullopt, s.colours.view(), kRegion);
  EXPECT_TRUE(always.searched());
  const int visible = always.visibleRotationPatches();
  ASSERT_GE(visible, 1);
  ASSERT_LE(visible, 10);

  config.searchBelowPatches = visible;  // as many as are in view: the IK has them, no search
  RotationSearch gated(s.model, s.camera, s.garment, config);
  EXPECT_EQ(gated.search(prior, std::nullopt, s.colours.view(), kRegion), prior);
  EXPECT_FALSE(gated.searched());
  EXPECT_EQ(gated.bestCandidate(), 0);

  config.searchBelowPatches = visible + 1;  // one more than in view: search
  RotationSearch searching(s.model, s.camera, s.garment, config);
  const HandPose& best = searching.search(prior, std::nullopt, s.colours.view(), kRegion);
  EXPECT_TRUE(searching.searched());
  EXPECT_EQ(best, always.search(prior, std::nullopt, s.colours.view(), kRegion));
}

TEST(RotationSearch, BadSettingsAreRefusedNamingTheField) {
  TrackerConfig config;
  EXPECT_TRUE(config.validate().isOk());
  EXPECT_FALSE(config.rotationSearch.enabled());  // off by default
  config.rotationSearch.neighbourCandidates = static_cast<int>(kMaxNeighbours) + 1;
  Status s = config.validate();
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("tracker.rotation_search.neighbour_candidates"), std::string::npos) << s.message();
  config.rotationSearch.neighbourCandidates = 4;
  EXPECT_TRUE(config.rotationSearch.enabled());
  config.rotationSearch.searchBelowPatches = -1;
  s = config.validate();
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("tracker.rotation_search.search_below_patches"), std::string::npos) << s.message();
  config.rotationSearch.searchBelowPatches = kPatchCount + 1;
  EXPECT_FALSE(config.validate().isOk());
  config.rotationSearch.searchBelowPatches = 3;
  EXPECT_TRUE(config.validate().isOk());
}

TEST(RotationSearch, SearchAllocatesNothing) {
  Scene s;
  RotationSearchConfig config{12.0f, 3, 2};
  config.score = RotationScore::kRotationPatches;
  config.neighbourCandidates = 2;
  RotationSearch search(s.model, s.camera, s.garment, config);
  std::mt19937 rng(3);
  const HandPose truth = s.truth(rng);
  s.observe(truth);
  const HandPose prior = s.turned(truth, 15.0f, rng);
  DatabaseWriter w(testing::testMetadata());
  for (std::uint32_t i = 0; i < 3; ++i) ASSERT_TRUE(w.add(testing::syntheticEntry(i)).isOk());
  const testing::OpenedDatabase db = testing::openBytes(testing::serialised(w));
  ASSERT_TRUE(db.view.isOk()) << db.view.message();
  const std::array<Neighbour, 3> neighbours{{{0, 10}, {1, 20}, {2, 30}}};
  search.setNeighbours(*db.view, neighbours, prior, prior);
  (void)search.search(prior, truth, s.colours.view(), kRegion);
  const long before = testing::allocationCount();
  for (int i = 0; i < 3; ++i) {
    search.setNeighbours(*db.view, neighbours, prior, prior);
    (void)search.search(prior, truth, s.colours.view(), kRegion);
  }
  EXPECT_EQ(testing::allocationCount(), before);
}

}  // namespace
}  // namespace chromocap::tracking
