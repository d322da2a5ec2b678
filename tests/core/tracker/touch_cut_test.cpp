// The touching-object cut's proposals (core/src/tracker/touch_cut.h): an object of one colour
// touching a hand is one component with it in the glove/background map but its own component in
// the colour map; it is proposed for removal (largest first, reaching the hand box's border),
// removed exactly and restored exactly, without allocation. Whether a removal is kept is the
// lookup's decision (Tracker::cutTouching; tests/tools/tracking).
#include "tracker/touch_cut.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "painted_ids.h"

namespace chromocap::tracking {
namespace {

using testing::paintHand;
using testing::paintBox;

constexpr int kWidth = 320, kHeight = 240;

int countId(const Image<std::uint8_t>& ids, const ImageRegion& r, std::uint8_t id) {
  int n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) n += ids.at(x, y) == id;
  return n;
}

TEST(TouchCut, ProposesAnObjectTouchingTheHandFirstAndRemovesExactlyIt) {
  Image<std::uint8_t> ids(kWidth, kHeight);
  paintHand(ids, 100, 50);
  // A purple (id 7) object against the palm's right side, reaching below the wrist: the crop's
  // box, grown across small gaps, spans hand and object.
  const ImageRegion object{156, 110, 206, 170};
  paintBox(ids, object, 7);
  const ImageRegion box{100, 50, 206, 170};
  TouchCut cut(kWidth, kHeight, {});
  const int n = cut.label(ids.view(), box);
  ASSERT_GE(n, 1);
  EXPECT_EQ(cut.candidatePixels(0), object.width() * object.height());
  const Image<std::uint8_t> before = ids;
  cut.clear(ids.view(), 0);
  EXPECT_EQ(countId(ids, box, 7), 0);
  for (std::uint8_t id = 1; id <= 5; ++id) EXPECT_EQ(countId(ids, box, id), countId(before, box, id)) << int(id);
  cut.restore(ids.view());
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) ASSERT_EQ(ids.at(x, y), before.at(x, y)) << x << "," << y;
}

// Only components that reach the box's border (an object that widened the box does) and hold
// at least minShare of its glove pixels are proposed, and at most `candidates`, largest first.
TEST(TouchCut, ProposesOnlyLargeComponentsOnTheBorderLargestFirst) {
  Image<std::uint8_t> ids(kWidth, kHeight);
  paintHand(ids, 100, 50);
  const ImageRegion box{100, 50, 156, 140};  // the hand alone: 56 x 90
  paintBox(ids, {120, 100, 124, 104}, 9);     // a 16-px speck inside the palm, off the border
  TouchCutParams params;
  params.candidates = 2;
  TouchCut cut(kWidth, kHeight, params);
  ASSERT_EQ(cut.label(ids.view(), box), 2);
  // The palm's columns are 14 x 50 = 700 px (column 2 less the speck's 16); each finger
  // 10 x 38 = 380 px: the two largest are palm columns.
  EXPECT_EQ(cut.candidatePixels(0), 700);
  EXPECT_EQ(cut.candidatePixels(1), 700);
  params.candidates = 4;
  params.minShare = 0.16f;  // of the box's 4,320 glove pixels: 691
  TouchCut strict(kWidth, kHeight, params);
  const int n = strict.label(ids.view(), box);
  EXPECT_EQ(n, 3);  // palm columns 1, 3 and 4; not column 2 (684 px without the speck), no finger
  for (int i = 0; i < n; ++i) EXPECT_EQ(strict.candidatePixels(i), 700);
}

TEST(TouchCut, LabelClearAndRestoreAllocateNothing) {
  Image<std::uint8_t> ids(kWidth, kHeight);
  paintHand(ids, 100, 50);
  paintBox(ids, {156, 110, 206, 170}, 7);
  TouchCut cut(kWidth, kHeight, {});
  const long before = testing::allocationCount();
  for (int i = 0; i < 3; ++i) {
    const int n = cut.label(ids.view(), {100, 50, 206, 170});
    ASSERT_GE(n, 1);
    cut.clear(ids.view(), 0);
    cut.restore(ids.view());
  }
  EXPECT_EQ(testing::allocationCount(), before);
}

TEST(TouchCut, ValidationNamesTheField) {
  TouchCutParams p;
  EXPECT_TRUE(validateTouchCutParams(p).isOk());
  p.candidates = kMaxTouchCandidates + 1;
  EXPECT_NE(validateTouchCutParams(p).message().find("touch_cut.candidates"), std::string::npos);
  p = {};
  p.margin = 1.0f;
  EXPECT_NE(validateTouchCutParams(p).message().find("touch_cut.margin"), std::string::npos);
  p = {};
  p.rounds = 0;
  EXPECT_NE(validateTouchCutParams(p).message().find("touch_cut.rounds"), std::string::npos);
}

}  // namespace
}  // namespace chromocap::tracking
