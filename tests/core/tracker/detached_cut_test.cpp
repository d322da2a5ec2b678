// The silhouette gate's connection test (core/src/tracker/detached_cut.h): a glove-coloured
// object inside the gate's reach but apart from the hand is cleared, the hand (a finger cut
// from the palm by a seam included) and an object touching it are kept, and a prediction the
// kept pixels explain too little of stands aside.
#include "tracker/detached_cut.h"

#include "tracker/silhouette_gate.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "painted_ids.h"

namespace chromocap::tracking {
namespace {

using testing::paintHand;
using testing::paintBox;

constexpr int kWidth = 640, kHeight = 480;

int countIds(const Image<std::uint8_t>& ids, const ImageRegion& r) {
  int n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) n += ids.at(x, y) != kBackground;
  return n;
}

struct Scene {
  Image<std::uint8_t> silhouette{kWidth, kHeight};
  Image<std::uint8_t> ids{kWidth, kHeight};
  ImageRegion whole = ImageRegion::whole(kWidth, kHeight);
  ImageRegion hand{200, 150, 256, 240};
  SilhouetteGate gate{kWidth, kHeight, {}};
  DetachedCut cut{kWidth, kHeight};
  Scene() {
    paintHand(silhouette, 200, 150);
    paintHand(ids, 200, 150);
    gate.predict(silhouette.view(), whole, 90);
  }
};

// A block 10 px right of the fingertips: inside the gate's 18 px reach, not touching the hand.
TEST(DetachedCut, ClearsAnObjectNearTheHandThatDoesNotTouchIt) {
  Scene s;
  const ImageRegion object{266, 140, 280, 190};
  paintBox(s.ids, object, 6);
  const int handPixels = countIds(s.ids, s.hand);
  const GateResult g = s.gate.apply(s.ids.view(), s.whole);
  ASSERT_TRUE(g.applied);
  EXPECT_GT(countIds(s.ids, object), 0) << "the gate alone keeps the part within its reach";
  const DetachedCutResult d = s.cut.apply(s.ids.view(), s.whole, s.gate, 4, 0.5f);
  EXPECT_TRUE(d.applied);
  EXPECT_EQ(countIds(s.ids, object), 0);
  EXPECT_EQ(countIds(s.ids, s.hand), handPixels) << "a finger apart from the palm was cut";
  EXPECT_EQ(d.kept, handPixels);
  EXPECT_GT(d.cut, 0);
}

// §5.3.3's re-classification must not take the cleared object back: allowed() is 0 on it, 1 on
// the hand, on the unclassified pixels near it and beyond the gate's reach (where the
// re-classification may find a hand that moved faster than the reach).
TEST(DetachedCut, TheRefineMaskExcludesWhatWasCleared) {
  Scene s;
  const ImageRegion object{266, 140, 280, 190};
  paintBox(s.ids, object, 6);
  s.gate.apply(s.ids.view(), s.whole);
  s.cut.apply(s.ids.view(), s.whole, s.gate, 4, 0.5f);
  const ConstIdImageView allowed = s.cut.allowed();
  int onObject = 0, objectInReach = 0, onHand = 0;  // the object's part the gate kept, the cut cleared
  for (int y = object.y0; y < object.y1; ++y)
    for (int x = object.x0; x < object.x1; ++x)
      if (s.gate.allows(x, y)) onObject += allowed.at(x, y), ++objectInReach;
  EXPECT_GT(objectInReach, 100);
  for (int y = s.hand.y0; y < s.hand.y1; ++y)
    for (int x = s.hand.x0; x < s.hand.x1; ++x) onHand += allowed.at(x, y);
  EXPECT_EQ(onObject, 0);
  EXPECT_EQ(onHand, s.hand.width() * s.hand.height());  // the seams between the fingers too
  EXPECT_EQ(allowed.at(500, 400), 1) << "beyond the gate's reach";
}

// An object that touches the hand is one component with it: the connection test keeps it (the
// gate's reach is what bounds it).
TEST(DetachedCut, KeepsAnObjectTouchingTheHand) {
  Scene s;
  paintBox(s.ids, {256, 200, 300, 230}, 7);
  s.gate.apply(s.ids.view(), s.whole);
  const int before = countIds(s.ids, s.whole);
  const DetachedCutResult d = s.cut.apply(s.ids.view(), s.whole, s.gate, 4, 0.5f);
  EXPECT_TRUE(d.applied);
  EXPECT_EQ(d.cut, 0);
  EXPECT_EQ(countIds(s.ids, s.whole), before);
}

// The hand 40 px from where it was predicted and apart from it: what is connected explains
// too little of the prediction, so nothing is cleared (the crop grows as without the cut).
TEST(DetachedCut, StandsAsideWhenTheKeptPixelsExplainTooLittle) {
  Scene s;
  Image<std::uint8_t> moved(kWidth, kHeight);
  paintHand(moved, 300, 150);
  const int before = countIds(moved, s.whole);
  const DetachedCutResult d = s.cut.apply(moved.view(), s.whole, s.gate, 4, 0.5f);
  EXPECT_FALSE(d.applied);
  EXPECT_EQ(d.cut, 0);
  EXPECT_EQ(countIds(moved, s.whole), before);
}

TEST(DetachedCut, AnUnarmedGateChangesNothing) {
  Scene s;
  s.gate.forget();
  paintBox(s.ids, {400, 300, 420, 320}, 6);
  const int before = countIds(s.ids, s.whole);
  const DetachedCutResult d = s.cut.apply(s.ids.view(), s.whole, s.gate, 4, 0.5f);
  EXPECT_FALSE(d.applied);
  EXPECT_EQ(countIds(s.ids, s.whole), before);
}

TEST(DetachedCut, AllocatesNothing) {
  Scene s;
  paintBox(s.ids, {266, 140, 280, 190}, 6);
  const long before = testing::allocationCount();
  s.cut.apply(s.ids.view(), s.whole, s.gate, 4, 0.5f);
  EXPECT_EQ(testing::allocationCount(), before);
}

}  // namespace
}  // namespace chromocap::tracking
