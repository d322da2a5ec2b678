// §5.3.5 white balance for the next frame and the §5.3.1 recovery from a cache of reference
// illuminations, on frames rendered under known colour casts.
#include "chromocap/colour_classifier.h"
#include "chromocap/white_balance_tracker.h"

#include "colour_test_util.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cstdio>

namespace chromocap {
namespace {

constexpr int kW = 320, kH = 240;

struct Scene {
  Image<std::uint8_t> patches{kW, kH};
  ImageRegion region{40, 0, 300, 240};
  int glove = 0;
  Scene() {
    testing::drawPatchHand(patches, 170, 150, 90);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) glove += patches.at(x, y) != 0;
  }
};

// The share of glove pixels classified with their true colour under `w`.
double correctShare(ColourClassifier& classifier, const Scene& scene, const RgbImage& frame, const WhiteBalanceQ12& w) {
  Image<std::uint8_t> ids(scene.region.width(), scene.region.height());
  classifier.classifyRegion(frame.view(), scene.region, w, {}, ids.view());
  int correct = 0;
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      const std::uint8_t p = scene.patches.at(x + scene.region.x0, y + scene.region.y0);
      correct += p != 0 && ids.at(x, y) == defaultGlove().patchColour[p - 1u];
    }
  }
  return static_cast<double>(correct) / scene.glove;
}

Mat3f warmCast() {  // what the camera sees: a warm light with some channel cross-talk
  Mat3f m;
  m << 1.0f, 0.06f, 0.0f, 0.03f, 0.8f, 0.02f, 0.0f, 0.05f, 0.55f;
  return m;
}

TEST(WhiteBalanceTracker, OneUpdateUnderAColourCastClassifies95PercentOfTheGlove) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Scene scene;
  RgbImage frame(kW, kH);
  testing::renderFrame(scene.patches, defaultGlove(), model, warmCast(), 2.5f, {100, 100, 100}, 1, frame);
  ColourClassifier classifier(model);
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), Mat3f::Identity());
  ASSERT_TRUE(tracker.isOk()) << tracker.message();
  const double before = correctShare(classifier, scene, frame, tracker->whiteBalanceQ12());
  const WhiteBalanceUpdate u = tracker->update(frame.view(), scene.region, std::as_const(scene.patches).view(), {});
  ASSERT_TRUE(u.updated);
  EXPECT_EQ(u.colours, kColourCount);
  EXPECT_TRUE(u.cached);
  const double after = correctShare(classifier, scene, frame, tracker->whiteBalanceQ12());
  std::printf("correct glove pixels under the cast: %.1f%% with W = I, %.1f%% after one update; |W* - W_true|_F = %.3f\n",
              100 * before, 100 * after, static_cast<double>((tracker->whiteBalance() - warmCast().inverse()).norm()));
  EXPECT_LT(before, 0.5);
  EXPECT_GE(after, 0.95);
  EXPECT_LT((tracker->whiteBalance() - warmCast().inverse()).norm(), 0.05f);
  EXPECT_EQ(tracker->references().size(), 2u);
}

// With the final pose a few pixels off, pixels of the background and of neighbouring patches
// fall under the rendered patches. Only the agreeing pixels keep them out of the means.
TEST(WhiteBalanceTracker, AgreeingPixelsAreMoreRobustToAMisalignedPose) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Scene scene;
  RgbImage frame(kW, kH);
  testing::renderFrame(scene.patches, defaultGlove(), model, warmCast(), 2.5f, {60, 140, 90}, 2, frame);
  Image<std::uint8_t> pose(kW, kH);
  testing::drawPatchHand(pose, 175, 147, 90);  // 5 and 3 pixels off
  // The refined colour map as the §5.3.3 classifier would give it under a nearly right W.
  const Mat3f nearlyRight = warmCast().inverse() * 1.03f;
  ColourClassifier classifier(model);
  Image<std::uint8_t> refined(scene.region.width(), scene.region.height());
  classifier.classifyRegion(frame.view(), scene.region, WhiteBalanceQ12::fromMatrix(nearlyRight), {}, refined.view());
  double error[2] = {0, 0};
  for (const bool agreeing : {false, true}) {
    WhiteBalanceTrackerConfig config;
    config.preferAgreeingPixels = agreeing;
    Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), nearlyRight, config);
    ASSERT_TRUE(tracker.isOk());
    const WhiteBalanceUpdate u = tracker->update(frame.view(), scene.region, std::as_const(pose).view(), std::as_const(refined).view());
    ASSERT_TRUE(u.updated);
    EXPECT_EQ(u.agreeing, agreeing);
    error[agreeing] = static_cast<double>((tracker->whiteBalance() - warmCast().inverse()).norm());
  }
  std::printf("|W* - W_true|_F with the pose 5,3 px off: all pixels under the pose %.3f, agreeing pixels %.3f\n",
              error[0], error[1]);
  EXPECT_LT(error[1], 0.5 * error[0]);
  EXPECT_LT(error[1], 0.05);
}

// Under a W far from the truth few pixels agree: the tracker falls back to all pixels.
TEST(WhiteBalanceTracker, FallsBackToAllPixelsWhenTooFewAgree) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Scene scene;
  RgbImage frame(kW, kH);
  testing::renderFrame(scene.patches, defaultGlove(), model, warmCast(), 2.5f, {100, 100, 100}, 3, frame);
  ColourClassifier classifier(model);
  Image<std::uint8_t> refined(scene.region.width(), scene.region.height());
  classifier.classifyRegion(frame.view(), scene.region, WhiteBalanceQ12{}, {}, refined.view());
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), Mat3f::Identity());
  ASSERT_TRUE(tracker.isOk());
  const WhiteBalanceUpdate u = tracker->update(frame.view(), scene.region, std::as_const(scene.patches).view(), std::as_const(refined).view());
  ASSERT_TRUE(u.updated);
  EXPECT_FALSE(u.agreeing);
  EXPECT_GE(correctShare(classifier, scene, frame, tracker->whiteBalanceQ12()), 0.95);
}

TEST(WhiteBalanceTracker, TooFewColoursVisibleKeepsW) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Scene scene;
  RgbImage frame(kW, kH);
  testing::renderFrame(scene.patches, defaultGlove(), model, warmCast(), 2.5f, {100, 100, 100}, 4, frame);
  // Only three patches of the pose are visible, of three colours: fewer than minColours = 4.
  std::array<std::uint8_t, 4> chosen{};
  std::array<bool, kColourCount + 1> seen{};
  int colours = 0;
  for (int p = 1; p <= kPatchCount && colours < 4; ++p) {
    const std::uint8_t c = defaultGlove().patchColour[static_cast<std::size_t>(p - 1)];
    if (seen[c]) continue;
    seen[c] = true;
    chosen[static_cast<std::size_t>(colours++)] = static_cast<std::uint8_t>(p);
  }
  Image<std::uint8_t> pose(kW, kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t p = scene.patches.at(x, y);
      if (p == chosen[0] || p == chosen[1] || p == chosen[2]) pose.at(x, y) = p;
    }
  }
  ASSERT_EQ(colours, 4);
  const Mat3f start = Mat3f::Identity() * 1.1f;
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), start);
  ASSERT_TRUE(tracker.isOk());
  const WhiteBalanceUpdate u = tracker->update(frame.view(), scene.region, std::as_const(pose).view(), {});
  EXPECT_FALSE(u.updated);
  EXPECT_EQ(u.colours, 3);
  EXPECT_EQ(tracker->whiteBalance(), start);
  EXPECT_EQ(tracker->references().size(), 1u);
  // No pose at all: nothing to estimate from.
  const Image<std::uint8_t> none(kW, kH);
  EXPECT_FALSE(tracker->update(frame.view(), scene.region, none.view(), {}).updated);
  // Four colours are enough.
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) pose.at(x, y) = scene.patches.at(x, y) == chosen[3] ? chosen[3] : pose.at(x, y);
  EXPECT_TRUE(tracker->update(frame.view(), scene.region, std::as_const(pose).view(), {}).updated);
}

// Illuminant A, then B (both learnt and cached), then A again from one frame to the next: the
// first classification under W_B finds under 40% of the glove, the search over the cache
// picks W_A, and the same frame classifies as well as before the switch.
TEST(WhiteBalanceTracker, CacheRecoversFromAnAbruptSwitchBetweenIlluminantsInOneFrame) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Scene scene;
  Mat3f castB;
  castB << 0.6f, 0.05f, 0.0f, 0.05f, 0.85f, 0.05f, 0.0f, 0.1f, 1.25f;  // a cold light
  RgbImage frameA(kW, kH), frameB(kW, kH);
  testing::renderFrame(scene.patches, defaultGlove(), model, warmCast(), 2.5f, {100, 100, 100}, 5, frameA);
  testing::renderFrame(scene.patches, defaultGlove(), model, castB, 2.5f, {100, 100, 100}, 6, frameB);
  ColourClassifier classifier(model);
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), Mat3f::Identity());
  ASSERT_TRUE(tracker.isOk());
  const ConstIdImageView pose = std::as_const(scene.patches).view();
  Image<std::uint8_t> ids(scene.region.width(), scene.region.height());
  // Learn A over two frames (the second update lands next to the first: not cached again).
  for (int i = 0; i < 2; ++i) {
    tracker->classify(classifier, frameA.view(), scene.region, {}, scene.glove, ids.view());
    const WhiteBalanceUpdate u = tracker->update(frameA.view(), scene.region, pose, std::as_const(ids).view());
    ASSERT_TRUE(u.updated);
    EXPECT_EQ(u.cached, i == 0);
  }
  const Mat3f wA = tracker->whiteBalance();
  const double correctA = correctShare(classifier, scene, frameA, tracker->whiteBalanceQ12());
  // B: the first frame searches the cache (identity and W_A) and then re-estimates.
  tracker->classify(classifier, frameB.view(), scene.region, {}, scene.glove, ids.view());
  ASSERT_TRUE(tracker->update(frameB.view(), scene.region, pose, std::as_const(ids).view()).updated);
  tracker->update(frameB.view(), scene.region, pose, {});
  const Mat3f wB = tracker->whiteBalance();
  ASSERT_GT((wA - wB).norm(), 0.5f);
  ASSERT_EQ(tracker->references().size(), 3u);  // identity, W_A, W_B
  // Back to A in one frame.
  const WhiteBalanceClassification c = tracker->classify(classifier, frameA.view(), scene.region, {}, scene.glove, ids.view());
  EXPECT_TRUE(c.searched);
  EXPECT_TRUE(c.switched);
  EXPECT_LT((tracker->whiteBalance() - wA).norm(), 1e-6f);
  const double recovered = correctShare(classifier, scene, frameA, tracker->whiteBalanceQ12());
  EXPECT_NEAR(recovered, correctA, 1e-9);
  EXPECT_GE(recovered, 0.95);
  EXPECT_GE(c.classification.glovePixels, static_cast<int>(0.95 * scene.glove));
  // The output holds the classification under W_A.
  int glove = 0;
  for (int y = 0; y < ids.height(); ++y)
    for (int x = 0; x < ids.width(); ++x) glove += ids.at(x, y) != 0;
  EXPECT_EQ(glove, c.classification.glovePixels);
  std::printf("after the switch back to A: %.1f%% of the glove under W_B's first pass -> %.1f%% under the cached W_A\n",
              100.0 * classifier.classifyRegion(frameA.view(), scene.region, WhiteBalanceQ12::fromMatrix(wB), {}, {}).glovePixels / scene.glove,
              100 * recovered);
}

// The glove lost while W had drifted to another light: the next frame expects nothing (no
// pose), so the 40% test alone never searched the cache and the glove stayed unclassified for
// good. With the tracker's minimum for a glove at all, the same frame searches and finds the
// set-up W again.
TEST(WhiteBalanceTracker, AfterALossTheMinimumGlovePixelsBringTheSetUpWBack) {
  const ColourModel model = testing::paletteModel(5.0f);
  const Scene scene;
  Mat3f castB;
  castB << 0.6f, 0.05f, 0.0f, 0.05f, 0.85f, 0.05f, 0.0f, 0.1f, 1.25f;
  RgbImage frameA(kW, kH), frameB(kW, kH);
  testing::renderFrame(scene.patches, defaultGlove(), model, warmCast(), 2.5f, {100, 100, 100}, 5, frameA);
  testing::renderFrame(scene.patches, defaultGlove(), model, castB, 2.5f, {100, 100, 100}, 6, frameB);
  ColourClassifier classifier(model);
  const Mat3f setUp = warmCast().inverse();
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), setUp);
  ASSERT_TRUE(tracker.isOk());
  const double correctSetUp = correctShare(classifier, scene, frameA, tracker->whiteBalanceQ12());
  ASSERT_GE(correctSetUp, 0.9);
  // W drifts to light B (as a wrong track's updates would move it).
  const ConstIdImageView pose = std::as_const(scene.patches).view();
  ASSERT_TRUE(tracker->update(frameB.view(), scene.region, pose, {}).updated);
  tracker->update(frameB.view(), scene.region, pose, {});
  ASSERT_GT((tracker->whiteBalance() - setUp).norm(), 0.5f);
  Image<std::uint8_t> ids(scene.region.width(), scene.region.height());
  const int minGlove = scene.glove / 2;
  // Nothing expected and no minimum: no search, the glove stays mostly unclassified.
  const WhiteBalanceClassification stuck = tracker->classify(classifier, frameA.view(), scene.region, {}, 0, ids.view());
  ASSERT_LT(stuck.classification.glovePixels, minGlove);
  EXPECT_FALSE(stuck.searched);
  // With the minimum: searched, back to the set-up W in the same frame.
  const WhiteBalanceClassification c = tracker->classify(classifier, frameA.view(), scene.region, {}, 0, ids.view(), minGlove);
  EXPECT_TRUE(c.searched);
  EXPECT_TRUE(c.switched);
  EXPECT_LT((tracker->whiteBalance() - setUp).norm(), 1e-6f);
  EXPECT_GE(c.classification.glovePixels, minGlove);
  EXPECT_NEAR(correctShare(classifier, scene, frameA, tracker->whiteBalanceQ12()), correctSetUp, 1e-9);
}

TEST(WhiteBalanceTracker, CacheHasAFixedCapacityAndValidatesItsConfig) {
  const ColourModel model = testing::paletteModel(5.0f);
  WhiteBalanceTrackerConfig config;
  config.cacheCapacity = 0;
  Result<WhiteBalanceTracker> bad = WhiteBalanceTracker::create(model, defaultGlove(), Mat3f::Identity(), config);
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.message().find("cacheCapacity"), std::string::npos);
  config = {};
  config.minColours = 2;
  EXPECT_NE(validateWhiteBalanceTrackerConfig(config).message().find("minColours"), std::string::npos);
  config = {};
  config.recoveryFraction = 1.5f;
  EXPECT_NE(validateWhiteBalanceTrackerConfig(config).message().find("recoveryFraction"), std::string::npos);
  // Capacity 3: a fourth distinct illuminant replaces the oldest learnt reference; the initial W
  // (the set-up's) is never the one dropped.
  config = {};
  config.cacheCapacity = 3;
  const Scene scene;
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), Mat3f::Identity(), config);
  ASSERT_TRUE(tracker.isOk());
  const std::array<Vec3f, 3> gains{Vec3f(1.0f, 0.7f, 0.5f), Vec3f(0.5f, 0.8f, 1.2f), Vec3f(0.9f, 0.6f, 0.9f)};
  for (const Vec3f& gain : gains) {
    RgbImage frame(kW, kH);
    testing::renderFrame(scene.patches, defaultGlove(), model, Mat3f(gain.asDiagonal()), 1.0f, {100, 100, 100}, 7, frame);
    ASSERT_TRUE(tracker->update(frame.view(), scene.region, std::as_const(scene.patches).view(), {}).cached);
  }
  ASSERT_EQ(tracker->references().size(), 3u);
  EXPECT_EQ(tracker->references()[0], Mat3f::Identity());
  EXPECT_LT((tracker->references()[1] - Mat3f(gains[2].cwiseInverse().asDiagonal())).norm(), 0.05f);
  EXPECT_LT((tracker->references()[2] - Mat3f(gains[1].cwiseInverse().asDiagonal())).norm(), 0.05f);
  // Capacity 1: the initial W only; nothing learnt is cached.
  config.cacheCapacity = 1;
  Result<WhiteBalanceTracker> single = WhiteBalanceTracker::create(model, defaultGlove(), Mat3f::Identity(), config);
  ASSERT_TRUE(single.isOk());
  RgbImage frame(kW, kH);
  testing::renderFrame(scene.patches, defaultGlove(), model, Mat3f(gains[0].asDiagonal()), 1.0f, {100, 100, 100}, 7, frame);
  const WhiteBalanceUpdate u = single->update(frame.view(), scene.region, std::as_const(scene.patches).view(), {});
  EXPECT_TRUE(u.updated);
  EXPECT_FALSE(u.cached);
  ASSERT_EQ(single->references().size(), 1u);
  EXPECT_EQ(single->references()[0], Mat3f::Identity());
}

}  // namespace
}  // namespace chromocap
