// The per-frame vision calls must not allocate (house rule: allocate at start-up, reuse).
// This executable replaces the global operator new to count allocations around each call.
#include "chromocap/colour_classifier.h"
#include "chromocap/distance_field.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/tiny_distance.h"
#include "chromocap/tiny_normalise.h"

#include "vision_test_util.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <cstdlib>
#include <utility>


namespace chromocap {
namespace {

TEST(VisionFramePath, DoesNotAllocate) {
  ColourModel model;
  for (int k = 0; k < kColourCount; ++k) {
    const auto& c = testing::kTestPalette[static_cast<std::size_t>(k)];
    model.colours[static_cast<std::size_t>(k)] = {Vec3f(c[0], c[1], c[2]), Mat3f::Identity() * 30.0f};
  }
  const long atStart = testing::allocationCount();
  ColourClassifier classifier(model);  // set-up: allowed to allocate
  EXPECT_GT(testing::allocationCount(), atStart) << "the counting hook is not installed";
  RgbImage rgb(320, 240);
  Image<std::uint8_t> drawn(320, 240), ids(320, 240), clean(320, 240);
  testing::drawHand(drawn, 160.0f, 120.0f, 50.0f, 0.4f);
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const std::uint8_t id = drawn.at(x, y);
      for (int ch = 0; ch < 3; ++ch) {
        rgb.pixel(x, y)[ch] = id == 0 ? 128 : static_cast<std::uint8_t>(testing::kTestPalette[id - 1u][static_cast<std::size_t>(ch)]);
      }
    }
  }
  TinyImage tiny, other;
  other.at(3, 3) = 2;
  TinyDistanceField field, otherField;
  computeDistanceField(other, otherField);
  Crop crop;

  const long before = testing::allocationCount();
  classifier.classify(rgb.view(), ids.view());
  denoiseIds(std::as_const(ids).view(), clean.view());
  const bool found = meanShiftCrop(std::as_const(clean).view(), MeanShiftParams{}, crop);
  normaliseToTiny(std::as_const(clean).view(), crop, tiny);
  computeDistanceField(tiny, field);
  const std::uint32_t d = tinyDistance(tiny, field, other, otherField) + tinyL2Distance(tiny, other);
  classifier.setWhiteBalance(Mat3f::Identity() * 1.01f);  // the per-frame W update
  const long during = testing::allocationCount() - before;

  EXPECT_EQ(during, 0);
  EXPECT_TRUE(found);
  EXPECT_GT(d, 0u);
  int same = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) same += ids.at(x, y) == drawn.at(x, y);
  }
  EXPECT_EQ(same, 320 * 240);  // the classifier recovered the drawn ids
}

}  // namespace
}  // namespace chromocap
