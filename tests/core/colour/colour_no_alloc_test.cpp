// The per-frame colour calls allocate nothing (house rule: size scratch at creation). This
// executable replaces the global operator new to count allocations around the calls.
#include "chromocap/colour_classifier.h"
#include "chromocap/pose_assisted_classifier.h"
#include "chromocap/white_balance_tracker.h"

#include "colour_test_util.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "allocation_counter.h"

#include <utility>

namespace chromocap {
namespace {

TEST(ColourFramePath, DoesNotAllocate) {
  const ColourModel model = testing::paletteModel(5.0f);
  Image<std::uint8_t> patches(320, 240), mask(320, 240, 1);
  testing::drawPatchHand(patches, 170, 150, 90);
  RgbImage frame(320, 240);
  Mat3f cast;
  cast << 1.0f, 0.05f, 0.0f, 0.0f, 0.8f, 0.0f, 0.0f, 0.05f, 0.6f;
  testing::renderFrame(patches, defaultGlove(), model, cast, 2.0f, {100, 100, 100}, 1, frame);
  const ImageRegion region{40, 0, 300, 240};

  const long atStart = chromocap::testing::allocationCount();
  ColourClassifier classifier(model, 320);  // set-up: allowed to allocate
  Result<PoseAssistedClassifier> pose = PoseAssistedClassifier::create(model, defaultGlove());
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(model, defaultGlove(), Mat3f::Identity());
  ASSERT_TRUE(pose.isOk() && tracker.isOk());
  EXPECT_GT(chromocap::testing::allocationCount(), atStart) << "the counting hook is not installed";
  Image<std::uint8_t> ids(region.width(), region.height()), colours(region.width(), region.height()),
      labels(region.width(), region.height()), full(320, 240);
  RegionClassifyOptions masked;
  masked.foreground = std::as_const(mask).view();

  const long before = chromocap::testing::allocationCount();
  classifier.setWhiteBalance(cast.inverse());
  classifier.classify(frame.view(), full.view());
  const int counted = classifier.classifyRegion(frame.view(), region, classifier.whiteBalanceQ12(), masked, {}).glovePixels;
  // Step 1 under W = I fails the 40% test and searches the cache (which holds only W = I).
  const WhiteBalanceClassification first = tracker->classify(classifier, frame.view(), region, {}, counted, ids.view());
  const WhiteBalanceUpdate update = tracker->update(frame.view(), region, std::as_const(patches).view(), std::as_const(ids).view());
  const WhiteBalanceClassification second = tracker->classify(classifier, frame.view(), region, masked, counted, ids.view());
  const PoseAssistedStats refined = pose->classify(
      {frame.view(), region, tracker->whiteBalanceQ12(), std::as_const(patches).view(), 180.0f, std::as_const(mask).view()},
      {colours.view(), labels.view()});
  const WhiteBalanceUpdate update2 = tracker->update(frame.view(), region, std::as_const(patches).view(), std::as_const(colours).view());
  const long during = chromocap::testing::allocationCount() - before;

  EXPECT_EQ(during, 0);
  EXPECT_TRUE(first.searched);
  EXPECT_TRUE(update.updated);
  EXPECT_FALSE(second.searched);
  EXPECT_GT(second.classification.glovePixels, counted * 95 / 100);
  EXPECT_GT(refined.classified, counted * 95 / 100);
  EXPECT_TRUE(update2.updated && update2.agreeing);
}

}  // namespace
}  // namespace chromocap
